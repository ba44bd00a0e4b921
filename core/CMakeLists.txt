eugene_module(core Eigen3::Eigen)

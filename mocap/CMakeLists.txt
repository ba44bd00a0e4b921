eugene_module(mocap eugene_core CGAL::CGAL)

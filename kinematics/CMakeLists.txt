eugene_module(kinematics PUBLIC eugene_mocap)

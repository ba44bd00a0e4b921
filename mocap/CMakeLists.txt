eugene_module(mocap PUBLIC eugene_core)

eugene_module(retarget eugene_mocap)

eugene_test_suite(mocap eugene_mocap)

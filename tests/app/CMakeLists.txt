eugene_test_suite(app eugene_mocap)

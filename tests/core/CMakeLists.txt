eugene_test_suite(core eugene_core)

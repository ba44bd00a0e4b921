eugene_test_suite(jobs eugene_jobs)

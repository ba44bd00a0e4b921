eugene_module(pipeline eugene_core)

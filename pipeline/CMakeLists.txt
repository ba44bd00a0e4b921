eugene_module(pipeline eugene_scenes)

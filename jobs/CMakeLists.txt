eugene_module(jobs PUBLIC eugene_pipeline eugene_exporters nlohmann_json::nlohmann_json)
target_compile_definitions(eugene_jobs PRIVATE EUGENE_VERSION="${PROJECT_VERSION}")

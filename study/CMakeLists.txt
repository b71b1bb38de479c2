# The study: a scenario's world, its work units, traffic recording through an injected
# recorder, the drives on the thread pool, resume and sharding, and the run folder's lifecycle.
sumonav_module(study
  SOURCES src/traffic_input.cpp src/scenario_world.cpp src/work_folder.cpp src/work_units.cpp src/study_pipeline.cpp
    src/streaming_units.cpp src/study.cpp src/ablation_study.cpp
  DEPS sumonav::core sumonav::maps sumonav::sensors sumonav::nav sumonav::results sumonav::sim sumonav::scenarios
    nlohmann_json::nlohmann_json)

# hexphys: the ODE world, the robot built from its description file, sensors, arena and the
# simulation object. Links hexcore; no Qt, no OSG.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)

add_library(hexphys STATIC
  robot_description.cpp
  ode_runtime.cpp
  hexapod.cpp
  simulation.cpp
  simulation_contacts.cpp
  simulation_config.cpp
  derived.cpp
  experiments/experiment_spec.cpp
  experiments/experiment_params.cpp
  experiments/models.cpp
  experiments/physics_params.cpp
  experiments/learning_params.cpp
  experiments/run_record.cpp
  experiments/prelearning.cpp
  experiments/run_experiment.cpp
  experiments/study.cpp
  experiments/parallel.cpp
  experiments/study_files.cpp
  experiments/study_maps.cpp
  experiments/study_resume.cpp
  experiments/study_stats.cpp
  experiments/study_curves.cpp
  experiments/merge_results.cpp
  experiments/walking_experiments.cpp
  experiments/learning_experiments.cpp
  experiments/landscape_experiment.cpp
  experiments/landscape_seeds.cpp
  experiments/scenario.cpp
  experiments/learning_session.cpp
  experiments/learn_recorder.cpp
  experiments/run_checkpoint.cpp
  recording/samples.cpp
  recording/frame_layout.cpp
  recording/run_recorder.cpp
  recording/recording.cpp
)
target_include_directories(hexphys PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hexphys PUBLIC hexcore PkgConfig::ODE Threads::Threads PRIVATE PkgConfig::TINYXML2 Boost::headers hexafly_options)
target_compile_definitions(hexphys PUBLIC HEXAFLY_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")

# hexphys: the ODE world, the robot built from its description file, sensors, the arena, the
# simulation object, the learning controller's hook-up to it and recordings. Links hexcore;
# no Qt, no OSG.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)

add_library(hexphys STATIC
  robot_description.cpp
  ode_runtime.cpp
  hexapod.cpp
  torque_limit_rows.cpp
  simulation.cpp
  simulation_contacts.cpp
  simulation_config.cpp
  arena_obstacles.cpp
  body_measures.cpp
  learning_session.cpp
  recording/plot_samples.cpp
  recording/frame_layout.cpp
  recording/run_recorder.cpp
  recording/recording_reader.cpp
)
target_link_libraries(hexphys PUBLIC hexcore PkgConfig::ODE Threads::Threads PRIVATE PkgConfig::TINYXML2 hexafly_options)

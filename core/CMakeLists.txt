# hexcore: the neural controller, the Motor Map and the file formats.
# Depends on the C++ standard library, Eigen, nlohmann_json and zlib (recordings) only: no Qt,
# no OSG, no ODE.
find_package(ZLIB REQUIRED)
add_library(hexcore STATIC
  cnn/cell.cpp
  cnn/cycle_phase.cpp
  cpg/legs.cpp
  cpg/gait.cpp
  cpg/command_network.cpp
  cpg/primitives.cpp
  cpg/primitive_design.cpp
  cpg/leg_kinematics.cpp
  cpg/phase_meter.cpp
  cpg/contact_gait.cpp
  cpg/cpg_controller.cpp
  io/atomic_file.cpp
  io/output_dir.cpp
  io/csv.cpp
  io/utf8.cpp
  io/text_file.cpp
  io/state_archive.cpp
  io/part_file.cpp
  io/recording_file.cpp
  io/resource_dir.cpp
  params/param.cpp
  params/signals.cpp
  learning/motor_map.cpp
  learning/map_order.cpp
  learning/motor_map_file.cpp
  learning/map_agent.cpp
  learning/speed_learner.cpp
  learning/gait_line_controller.cpp
  learning/avoidance_reflex.cpp
  learning/phase_box.cpp
)
# Every project header is included by its path from the project root ("core/cpg/gait.h",
# "lab/studies/study.h"), so a header's layer shows in its path.
target_include_directories(hexcore PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hexcore PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE ZLIB::ZLIB hexafly_options)

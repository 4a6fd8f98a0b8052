# Tests mirror the source tree: tests/core/<dir>/tst_<file>.cpp tests core/<dir>/<file>.cpp.
find_package(GTest REQUIRED)
include(GoogleTest)

function(hexafly_gtest name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main hexafly_options)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

hexafly_gtest(tst_core
  core/cnn/tst_cell.cpp
  core/cnn/tst_cycle_phase.cpp
  core/cpg/tst_command_network.cpp
  core/cpg/tst_phase_convergence.cpp
  core/cpg/tst_motor_neurons.cpp
  core/cpg/tst_primitives.cpp
  core/cpg/tst_phase_meter.cpp
  core/cpg/tst_contact_gait.cpp
  core/cpg/tst_cpg_controller.cpp
  core/io/tst_atomic_file.cpp
  core/io/tst_recording_file.cpp
  core/learning/tst_motor_map.cpp
  core/learning/tst_motor_map_local.cpp
  core/learning/tst_motor_map_outputs.cpp
  core/learning/tst_map_order.cpp
  core/learning/tst_speed_learner.cpp
  core/learning/tst_gait_line_controller.cpp
  core/learning/tst_avoidance_reflex.cpp
  core/learning/tst_phase_box.cpp
)
target_link_libraries(tst_core PRIVATE hexcore)

hexafly_gtest(tst_cli app/tst_cli.cpp)
target_link_libraries(tst_cli PRIVATE hexcli)
target_compile_definitions(tst_cli PRIVATE HEXAFLY_EXE="$<TARGET_FILE:hexafly>")
add_dependencies(tst_cli hexafly)
hexafly_gtest(tst_result_folder app/tst_result_folder.cpp)
target_link_libraries(tst_result_folder PRIVATE hexcli)
target_compile_definitions(tst_result_folder PRIVATE HEXAFLY_EXE="$<TARGET_FILE:hexafly>")
add_dependencies(tst_result_folder hexafly)

hexafly_gtest(tst_physics
  physics/tst_robot_description.cpp
  physics/tst_hexapod.cpp
  physics/tst_simulation.cpp
  physics/tst_gait_physics.cpp
  physics/tst_learning_session.cpp
  physics/tst_determinism.cpp
  physics/tst_body_measures.cpp
  physics/tst_torque_limit_rows.cpp
  physics/recording/tst_recording_reader.cpp
)
# (The physics tests drive the robot through the lab's runners.)
target_link_libraries(tst_physics PRIVATE hexlab)

hexafly_gtest(tst_lab
  lab/tst_recovery.cpp
  lab/tst_checkpoint.cpp
  lab/tst_scenario.cpp
  lab/tst_reflex_turn.cpp
  lab/tst_models.cpp
  lab/tst_gait_line_baseline.cpp
  lab/tst_ladder.cpp
  lab/tst_segment_starts.cpp
  lab/tst_speed_control_env.cpp
  lab/tst_run_costs.cpp
  lab/tst_prelearning.cpp
  lab/tst_rollback.cpp
  lab/tst_landscape_seeds.cpp
  lab/tst_parallel.cpp
)
target_link_libraries(tst_lab PRIVATE hexlab)

hexafly_gtest(tst_report_landscape lab/tst_report_landscape.cpp)
target_link_libraries(tst_report_landscape PRIVATE hexfigures)

# Widget tests (QTest). tst_workbench runs offscreen with no display; tst_gl_view needs an X
# server with OpenGL (label gl: scripts/test.sh runs it under xvfb-run) and skips without one.
find_package(Qt5 5.15 REQUIRED COMPONENTS Test)
foreach(t tst_workbench tst_replay tst_commands tst_gl_view tst_decimating_curve tst_parameter_inspector)
  add_executable(${t} widgets/${t}.cpp)
  set_target_properties(${t} PROPERTIES AUTOMOC ON)
  target_link_libraries(${t} PRIVATE hexgui Qt5::Test hexafly_options)
endforeach()
add_test(NAME tst_workbench COMMAND tst_workbench)
set_tests_properties(tst_workbench PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 300)
target_compile_definitions(tst_parameter_inspector PRIVATE HEXAFLY_PROGRAM="$<TARGET_FILE:hexafly>")
add_dependencies(tst_parameter_inspector hexafly)
add_test(NAME tst_parameter_inspector COMMAND tst_parameter_inspector)
set_tests_properties(tst_parameter_inspector PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 300)
add_test(NAME tst_commands COMMAND tst_commands)
set_tests_properties(tst_commands PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 300)
add_test(NAME tst_decimating_curve COMMAND tst_decimating_curve)
set_tests_properties(tst_decimating_curve PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 300)
add_test(NAME tst_replay COMMAND tst_replay)
set_tests_properties(tst_replay PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 300)
add_test(NAME tst_gl_view COMMAND tst_gl_view)
set_tests_properties(tst_gl_view PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=xcb;LP_NUM_THREADS=2"
                     LABELS gl SKIP_REGULAR_EXPRESSION "SKIP   :" TIMEOUT 300)

# The workbench's soak and the seeded GUI monkey (tests/widgets/gui_soak.cpp; README,
# "Development"). The suite lets the monkey loose for 20 s: it must survive, never leave the
# GUI thread silent for 10 s, and no posted event may wait 5 s (the 100-ms target is the
# 10-minute run's, measured on a quiet machine, not asserted on a loaded one).
add_executable(hexafly_gui_soak widgets/gui_soak.cpp)
target_link_libraries(hexafly_gui_soak PRIVATE hexgui hexafly_options)
target_compile_definitions(hexafly_gui_soak PRIVATE HEXAFLY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# (Not in the sanitizer builds yet: it has not been run under them.)
if(NOT HEXAFLY_SANITIZE AND NOT HEXAFLY_TSAN)
  add_test(NAME gui_monkey COMMAND hexafly_gui_soak monkey 20 1 5000)
  set_tests_properties(gui_monkey PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=xcb;LP_NUM_THREADS=2" LABELS gl TIMEOUT 120)
endif()

# A soak's CSV as figures (README, "Reliability"); a malformed CSV is refused with status 2.
add_executable(hexafly_soak_figure widgets/soak_figure.cpp)
target_link_libraries(hexafly_soak_figure PRIVATE hexgui hexafly_options)
add_test(NAME soak_figure COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/tst_soak_figure.sh $<TARGET_FILE:hexafly_soak_figure>)
set_tests_properties(soak_figure PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 60)

# The sources match .clang-format (scripts/format.sh formats them).
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  add_test(NAME clang_format COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/format.sh --check)
endif()

# scripts/study_parallel.sh: shards run by GNU parallel and merged equal one process.
add_test(NAME study_parallel COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/tst_study_parallel.sh $<TARGET_FILE:hexafly>)
set_tests_properties(study_parallel PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
# A study killed with SIGKILL mid-way resumes (--resume) to the uninterrupted result.
add_test(NAME study_resume COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/tst_study_resume.sh $<TARGET_FILE:hexafly>)
set_tests_properties(study_resume PROPERTIES TIMEOUT 300)
add_test(NAME run_resume COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/tst_run_resume.sh $<TARGET_FILE:hexafly>)
set_tests_properties(run_resume PROPERTIES TIMEOUT 300)
# cmake --install into a temporary prefix; the installed program walks and opens the workbench
# with the source tree out of reach.
add_test(NAME install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/tst_install.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                              $<IF:$<BOOL:${HEXAFLY_PYTHON}>,python,no-python>)
set_tests_properties(install PROPERTIES TIMEOUT 120)
# scripts/study_slurm.sh on a one-node SLURM cluster started for the test (skipped, saying why,
# where its daemons cannot start).
add_test(NAME slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/tst_slurm.sh $<TARGET_FILE:hexafly> ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
# The paper report (shortened) under every model, its shared maps, its resume and its refusals.
add_test(NAME paper_report COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/tst_paper_report.sh $<TARGET_FILE:hexafly>)
set_tests_properties(paper_report PROPERTIES TIMEOUT 600)

# docs/RESULTS.md is what scripts/render_results.py renders from the data in docs/results/ (no
# measured table is typed by hand). Debian's python3, which has python3-scipy (setup.sh).
find_program(HEXAFLY_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(HEXAFLY_PYTHON3)
  # The layering (core <- physics <- lab <- widgets/app), no include cycle, no GUI in the engine.
  add_test(NAME layers COMMAND ${HEXAFLY_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/check_layers.py ${PROJECT_SOURCE_DIR})
  add_test(NAME results_rendered COMMAND ${HEXAFLY_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/render_results.py --check)
endif()
# The Python module (python/): pytest over tests/python, importing it from the build tree and
# comparing it with the program (HEXAFLY_PROGRAM).
if(HEXAFLY_PYTHON3 AND HEXAFLY_PYTHON)
  add_test(NAME python COMMAND ${HEXAFLY_PYTHON3} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python PROPERTIES TIMEOUT 900
                       ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;HEXAFLY_PROGRAM=$<TARGET_FILE:hexafly>")
  # docs/PARAMETERS.md is what scripts/render_parameters.py renders from the registry.
  add_test(NAME parameters_rendered COMMAND ${HEXAFLY_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/render_parameters.py --check)
  set_tests_properties(parameters_rendered PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
endif()

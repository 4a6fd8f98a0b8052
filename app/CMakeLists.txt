# hexcli: the command-line layer (a library so the tests can exercise the parser directly).
add_library(hexcli STATIC cli.cpp cli_study_options.cpp help.cpp dispatch.cpp console_progress.cpp learn_figures.cpp paper_report.cpp
  paper_report_experiments.cpp paper_report_comparison.cpp paper_report_ladder.cpp paper_report_landscape.cpp
  study_figures.cpp fig52.cpp)
target_include_directories(hexcli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hexcli PUBLIC hexcore hexphys hexplots PRIVATE hexafly_options)

add_executable(hexafly main.cpp)
target_compile_definitions(hexafly PRIVATE HEXAFLY_VERSION="${PROJECT_VERSION}")
target_link_libraries(hexafly PRIVATE hexcli hexgui hexafly_options)

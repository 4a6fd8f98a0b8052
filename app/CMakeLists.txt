# hexcli: the command-line layer (a library so the tests can exercise the parser directly).
add_library(hexcli STATIC cli.cpp cli_parsers.cpp help.cpp dispatch.cpp)
target_link_libraries(hexcli PUBLIC hexlab hexfigures PRIVATE hexafly_options)

add_executable(hexafly main.cpp)
target_compile_definitions(hexafly PRIVATE HEXAFLY_VERSION="${PROJECT_VERSION}")
target_link_libraries(hexafly PRIVATE hexcli hexgui hexafly_options)

cmake_minimum_required(VERSION 3.16)
project(hexafly VERSION 0.1.0 LANGUAGES CXX)

# hexafly: a workbench for CNN-CPG hexapod locomotion (see README.md).
# Targets and their one-way dependencies (a lower layer never links an upper one):
#   hexcore    (core/)             neural controller, Motor Map, file formats -> Eigen, nlohmann_json, zlib
#   hexphys    (physics/)          ODE robot, simulation, recordings          -> hexcore, ODE, tinyxml2 (no Qt)
#   hexlab     (lab/)              registry, models, runners, studies, report -> hexphys (no Qt)
#   hexplots   (widgets/plots/)    Qwt plot classes (figures and docks)       -> hexcore, Qt5 Widgets, Qwt
#   hexfigures (widgets/figures/)  headless figures of runs, studies, report  -> hexplots, hexlab
#   hexgui     (widgets/scene, widgets/workbench)  the 3D view and workbench  -> hexplots, hexlab, OSG
#   hexcli, hexafly (app/)         the command line and the program           -> everything above
#   _hexafly   (python/)           the Python module                          -> hexlab (no Qt)
# Headers are included by their path from the project root ("lab/studies/study.h").

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(HEXAFLY_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HEXAFLY_WERROR "Treat warnings as errors" OFF)
option(HEXAFLY_BUILD_TESTS "Build the test suite" ON)
option(HEXAFLY_BUILD_BENCH "Build the benchmarks (needs Google Benchmark)" ON)
option(HEXAFLY_TSAN "Build with ThreadSanitizer (scripts/test.sh --tsan)" OFF)
option(HEXAFLY_FUZZ "Build the libFuzzer targets (clang; ASan + UBSan; see tests/fuzz/README.md)" OFF)
option(HEXAFLY_PYTHON "Build the Python module (python/; needs pybind11, Debian's pybind11-dev)" ON)

# Warnings and floating-point discipline for every target of this project.
# -ffp-contract=off: no fused multiply-add contraction, so the same source gives the same
# trajectory regardless of what the optimiser decides (determinism, see docs/ARCHITECTURE.md).
add_library(hexafly_options INTERFACE)
# Qt without the signals/slots/emit keywords (core uses "signals" as a plain name): Q_SIGNALS, Q_SLOTS, Q_EMIT.
target_compile_definitions(hexafly_options INTERFACE QT_NO_KEYWORDS)
target_compile_options(hexafly_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion -ffp-contract=off)
if(HEXAFLY_WERROR)
  target_compile_options(hexafly_options INTERFACE -Werror)
endif()
if(HEXAFLY_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HEXAFLY_FUZZ needs clang: CXX=clang++ cmake -DHEXAFLY_FUZZ=ON ...")
  endif()
  # Coverage for libFuzzer in every library; the fuzz targets link libFuzzer's main.
  target_compile_options(hexafly_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(hexafly_options INTERFACE -fsanitize=address,undefined)
elseif(HEXAFLY_TSAN)
  target_compile_options(hexafly_options INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(hexafly_options INTERFACE -fsanitize=thread)
elseif(HEXAFLY_SANITIZE)
  target_compile_options(hexafly_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(hexafly_options INTERFACE -fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
find_package(Boost 1.74 REQUIRED)  # Boost.Math: distributions and tests (header-only)
find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets Svg PrintSupport)
find_package(PkgConfig REQUIRED)
pkg_check_modules(QWT REQUIRED IMPORTED_TARGET Qt5Qwt6)

# The program finds its resources relative to itself (core/io/resource_dir.h): installed, in
# PREFIX/share/hexafly/resources; in a build tree, through this link to the sources' folder.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/hexafly)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/resources ${CMAKE_BINARY_DIR}/share/hexafly/resources SYMBOLIC)

# The Python module: on where pybind11 is found. Every library is then position-independent,
# so the module and the program are built from the same objects.
if(HEXAFLY_PYTHON AND NOT HEXAFLY_FUZZ)
  # Debian's Python (its numpy and pandas are the module's), not another one first in PATH.
  if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python COMPONENTS Interpreter Development.Module QUIET)
  find_package(pybind11 CONFIG QUIET)
  if(pybind11_FOUND AND Python_FOUND)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  else()
    message(STATUS "pybind11 not found (apt-get install pybind11-dev): the Python module is not built")
    set(HEXAFLY_PYTHON OFF)
  endif()
endif()

add_subdirectory(core)
add_subdirectory(physics)
add_subdirectory(lab)
add_subdirectory(widgets)
add_subdirectory(app)
if(HEXAFLY_PYTHON AND NOT HEXAFLY_FUZZ)
  add_subdirectory(python)
endif()

# cmake --install BUILD --prefix P: P/bin/hexafly, P/share/hexafly/resources, a desktop entry and
# an icon; cpack -G DEB (in BUILD) makes the Debian package of the same.
include(GNUInstallDirs)
install(TARGETS hexafly RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY resources/robots resources/scenarios DESTINATION ${CMAKE_INSTALL_DATADIR}/hexafly/resources)
install(FILES resources/hexafly.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/hexafly/resources)
install(FILES resources/hexafly.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES resources/hexafly.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME hexafly)
set(CPACK_PACKAGE_VENDOR "hexafly")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Workbench for CNN-CPG hexapod locomotion: an ODE-simulated Drosophila-like robot, its Motor Map and the paper's experiments")
set(CPACK_PACKAGE_CONTACT "hexafly developers <hexafly@localhost>")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_STRIP_FILES TRUE)  # (the package without debug information)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
# The program and its resources; the Python package (component python) installs with
# cmake --install, where its site-packages folder is known.
set(CPACK_INSTALL_CMAKE_PROJECTS "${CMAKE_BINARY_DIR};hexafly;Unspecified;/")
include(CPack)

if(HEXAFLY_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HEXAFLY_BUILD_TESTS OR HEXAFLY_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(HEXAFLY_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: benchmarks are not built")
  endif()
endif()

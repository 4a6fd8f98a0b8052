# The Python module (python/hexafly/): the package's .py files and the extension _hexafly, built
# from the engine and the lab (no Qt). BUILD/python is importable as it is:
#   PYTHONPATH=BUILD/python python3 -c "import hexafly"
# and `cmake --install` puts the package (with its resources) in HEXAFLY_PYTHON_DIR.
# (Python and pybind11 are found by the top-level CMakeLists.txt.)

set(HEXAFLY_PY_OUT ${CMAKE_BINARY_DIR}/python/hexafly)
pybind11_add_module(_hexafly
  bindings/module.cpp
  bindings/runs.cpp
  bindings/simulation.cpp
  bindings/recordings.cpp
  bindings/envs.cpp
)
target_link_libraries(_hexafly PRIVATE hexlab hexafly_options)
set_target_properties(_hexafly PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${HEXAFLY_PY_OUT})

# The package's Python files, copied beside the extension whenever they change.
file(GLOB HEXAFLY_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hexafly/*.py)
set(HEXAFLY_PY_COPIES)
foreach(f ${HEXAFLY_PY_FILES})
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${HEXAFLY_PY_OUT}/${name} COMMAND ${CMAKE_COMMAND} -E copy ${f} ${HEXAFLY_PY_OUT}/${name}
                     DEPENDS ${f})
  list(APPEND HEXAFLY_PY_COPIES ${HEXAFLY_PY_OUT}/${name})
endforeach()
add_custom_target(hexafly_python ALL DEPENDS ${HEXAFLY_PY_COPIES} _hexafly)

# (Under the prefix ~/.local that is Python's user site, which it imports from as it is.)
set(HEXAFLY_PYTHON_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages" CACHE PATH
    "Where cmake --install puts the Python package hexafly (relative to the prefix)")
install(TARGETS _hexafly LIBRARY DESTINATION ${HEXAFLY_PYTHON_DIR}/hexafly COMPONENT python)
install(FILES ${HEXAFLY_PY_FILES} DESTINATION ${HEXAFLY_PYTHON_DIR}/hexafly COMPONENT python)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/robots ${PROJECT_SOURCE_DIR}/resources/scenarios
        DESTINATION ${HEXAFLY_PYTHON_DIR}/hexafly/resources COMPONENT python)

# Fuzz targets (docs: tests/fuzz/README.md). Each target is one LLVMFuzzerTestOneInput.
#   normal build: <target>_replay replays the seed corpus and every input that ever crashed
#                 (tests/fuzz/corpus/<name>, tests/fuzz/crashes/<name>) as a CTest test;
#   HEXAFLY_FUZZ=ON (clang): <target> is a libFuzzer binary with ASan + UBSan.
set(hexafly_fuzz_targets robot scenario motor_map cli recording)
set(fuzz_lib_robot hexlab)
set(fuzz_lib_scenario hexlab)
set(fuzz_lib_motor_map hexcore)
set(fuzz_lib_cli hexcli)
set(fuzz_lib_recording hexlab)

foreach(name ${hexafly_fuzz_targets})
  if(HEXAFLY_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_libraries(fuzz_${name} PRIVATE ${fuzz_lib_${name}} hexafly_options)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endif()
  add_executable(fuzz_${name}_replay fuzz_${name}.cpp replay_main.cpp)
  target_link_libraries(fuzz_${name}_replay PRIVATE ${fuzz_lib_${name}} hexafly_options)
  if(HEXAFLY_BUILD_TESTS)
    set(dirs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/crashes/${name})
      list(APPEND dirs ${CMAKE_CURRENT_SOURCE_DIR}/crashes/${name})
    endif()
    add_test(NAME fuzz_replay_${name} COMMAND fuzz_${name}_replay ${dirs})
    set_tests_properties(fuzz_replay_${name} PROPERTIES TIMEOUT 300 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  endif()
endforeach()

# libFuzzer targets: tests/fuzz/fuzz_<name>.cpp, seeded from corpus/<name>/.
# Each is registered twice with CTest: a timed fuzzing run (SHADELAB_FUZZ_SECONDS,
# default 20; `make fuzz` runs longer) and a replay of the committed regression inputs.
file(GLOB SHADELAB_FUZZ_TARGETS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(source IN LISTS SHADELAB_FUZZ_TARGETS)
  get_filename_component(target ${source} NAME_WE)
  string(REGEX REPLACE "^fuzz_" "" name ${target})
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE shadelab_core)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  add_test(NAME ${target}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:${target}>
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${CMAKE_CURRENT_BINARY_DIR}/artifacts/${name})
  add_test(NAME ${target}_regressions
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh --replay $<TARGET_FILE:${target}>
                   ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
endforeach()

include(GoogleTest)

# Unit tests of core/: no window, no GL, no ImGui.
file(GLOB SHADELAB_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_executable(core_tests ${SHADELAB_CORE_TESTS})
target_link_libraries(core_tests PRIVATE shadelab_core GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)

# Tests of the shadelab executable, run as a user runs it.
file(GLOB SHADELAB_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(cli_tests ${SHADELAB_CLI_TESTS})
target_include_directories(cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# nlohmann_json parses the --json output independently of the code that writes it.
target_link_libraries(cli_tests PRIVATE shadelab_core nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
# Node runs the independent schema validator (Ajv, tests/schema); make test installs both.
find_program(SHADELAB_NODE_EXECUTABLE node)
if(NOT SHADELAB_NODE_EXECUTABLE)
  set(SHADELAB_NODE_EXECUTABLE "")
endif()
target_compile_definitions(cli_tests PRIVATE SHADELAB_EXE="$<TARGET_FILE:shadelab>"
                           SHADELAB_NODE="${SHADELAB_NODE_EXECUTABLE}")
add_dependencies(cli_tests shadelab)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)

# The installation (docs/install.md): an installed and moved prefix, the man
# pages, the bash completion, the Debian package. Shell scripts; exit code 77
# means a tool they need is missing (skipped, not failed).
# Tests name the shipped presets and test data by their place in the source tree.
add_compile_definitions(SHADELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set(_install_tests ${CMAKE_CURRENT_SOURCE_DIR})
set(_scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch)
find_program(SHADELAB_BASH bash REQUIRED)

add_test(NAME install.relocated
  COMMAND ${SHADELAB_BASH} ${_install_tests}/relocated_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${_scratch}/relocated)
add_test(NAME install.man_pages
  COMMAND ${SHADELAB_BASH} ${_install_tests}/man_pages_test.sh ${PROJECT_BINARY_DIR} $<TARGET_FILE:shadelab>)
add_test(NAME install.completion
  COMMAND ${SHADELAB_BASH} ${_install_tests}/completion_test.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:shadelab> ${_scratch}/completion)
add_test(NAME install.package
  COMMAND ${SHADELAB_BASH} ${_install_tests}/package_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${_scratch}/package)
set_tests_properties(install.relocated install.man_pages install.completion install.package
  PROPERTIES SKIP_RETURN_CODE 77 LABELS install)
set_tests_properties(install.package PROPERTIES TIMEOUT 600)  # a cap against a hang: sanitized binaries pack slowly
set_tests_properties(install.man_pages PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The search order for the shipped presets, as a unit (no installation needed).
if(TARGET GTest::gtest)
  add_executable(install_unit_tests search_order_test.cpp)
  target_link_libraries(install_unit_tests PRIVATE shadelab_core GTest::gtest GTest::gtest_main)
  target_compile_definitions(install_unit_tests PRIVATE SHADELAB_TEST_BUILD_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(install_unit_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)
endif()

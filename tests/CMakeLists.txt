# Tests name the shipped presets and test data by their place in the source tree.
add_compile_definitions(SHADELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
include(GoogleTest)

# Unit tests of core/: no window, no GL, no ImGui.
file(GLOB SHADELAB_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_executable(core_tests ${SHADELAB_CORE_TESTS})
target_link_libraries(core_tests PRIVATE shadelab_core GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)

# Unit tests of the headless commands' parts: output templates, shards, escaping.
file(GLOB SHADELAB_CLI_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli_units/*.cpp)
add_executable(cli_unit_tests ${SHADELAB_CLI_UNIT_TESTS})
target_include_directories(cli_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cli_unit_tests PRIVATE shadelab_cli GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json)
gtest_discover_tests(cli_unit_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)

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

if(SHADELAB_GUI)
  # The editor's session: document, worker, settings and autosave; no window, no GL.
  file(GLOB SHADELAB_SESSION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/session/*.cpp)
  add_executable(session_tests ${SHADELAB_SESSION_TESTS})
  target_link_libraries(session_tests PRIVATE shadelab_session nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
  gtest_discover_tests(session_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)

  # The editor's own parts that need no window (the frame log).
  file(GLOB SHADELAB_EDITOR_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/editor/*.cpp)
  add_executable(editor_tests ${SHADELAB_EDITOR_TESTS})
  target_link_libraries(editor_tests PRIVATE shadelab_editor GTest::gtest GTest::gtest_main)
  gtest_discover_tests(editor_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)

  # The panels, driven headlessly on a bare ImGui context (no window).
  file(GLOB SHADELAB_UI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ui/*.cpp)
  add_executable(ui_tests ${SHADELAB_UI_TESTS})
  target_include_directories(ui_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(ui_tests PRIVATE shadelab_session shadelab_ui GTest::gtest GTest::gtest_main)
  gtest_discover_tests(ui_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)

  # The real executable under Xvfb (xvfb-run, xdotool, ImageMagick's import).
  file(GLOB SHADELAB_E2E_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/e2e/*.cpp)
  add_executable(e2e_tests ${SHADELAB_E2E_TESTS})
  target_include_directories(e2e_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(e2e_tests PRIVATE shadelab_core GTest::gtest GTest::gtest_main)
  target_compile_definitions(e2e_tests PRIVATE SHADELAB_EXE="$<TARGET_FILE:shadelab>")
  add_dependencies(e2e_tests shadelab)
  # One X server at a time keeps them quick and steady on 2 cores.
  gtest_discover_tests(e2e_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES PROPERTIES RUN_SERIAL TRUE TIMEOUT 180)
endif()

# The house's include rules (docs/architecture.md): no compiler, no window.
add_test(NAME ArchitectureIncludes
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_includes.py ${PROJECT_SOURCE_DIR})

# The installation: install, relocate, man pages, completion, package (docs/install.md).
add_subdirectory(install)

# Every shell example of README.md and docs/*.md, run against an installed
# prefix in a scratch folder (tests/docs/run_examples.py says what counts).
add_test(NAME DocExamples
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/run_examples.py
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/doc-examples)
set_tests_properties(DocExamples PROPERTIES TIMEOUT 1800 RUN_SERIAL TRUE)

# The Python package (tests/python, pytest): one test per file, with this build
# tree's package and the interpreter it was built for. Not registered without
# pytest; a file whose imports are missing (numpy, distributed) skips.
if(TARGET _shadelab)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE _shadelab_no_pytest
                  OUTPUT_QUIET ERROR_QUIET)
  if(_shadelab_no_pytest)
    message(STATUS "pytest not found for ${Python3_EXECUTABLE}: tests/python are not registered")
  else()
    file(GLOB SHADELAB_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
    foreach(test_file IN LISTS SHADELAB_PYTHON_TESTS)
      get_filename_component(test_name ${test_file} NAME_WE)
      add_test(NAME Python.${test_name}
               COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                       --basetemp=${CMAKE_CURRENT_BINARY_DIR}/pytest-${test_name} ${test_file})
      set_tests_properties(Python.${test_name} PROPERTIES
        ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;SHADELAB_BUILD_DIR=${PROJECT_BINARY_DIR};SHADELAB_EXE=$<TARGET_FILE:shadelab>;SHADELAB_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
        TIMEOUT 600)
    endforeach()
    # The Dask sweep starts two worker processes of its own.
    if(TEST Python.test_sweep_dask)
      set_tests_properties(Python.test_sweep_dask PROPERTIES PROCESSORS 2)
    endif()
  endif()
endif()

# Shadelab's OpenGL terms against Mesa's OSMesa (fixed function and GLSL): docs/model.md.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(SHADELAB_TEST_OSMESA QUIET IMPORTED_TARGET osmesa)
endif()
if(SHADELAB_TEST_OSMESA_FOUND)
  file(GLOB SHADELAB_OPENGL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/opengl/*.cpp)
  add_executable(opengl_tests ${SHADELAB_OPENGL_TESTS})
  target_link_libraries(opengl_tests PRIVATE shadelab_core PkgConfig::SHADELAB_TEST_OSMESA GTest::gtest GTest::gtest_main)
  gtest_discover_tests(opengl_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES PROPERTIES
                       ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/opengl/lsan.supp")
else()
  message(STATUS "OSMesa not found: tests/opengl is not built (make test installs libosmesa6-dev)")
endif()

# The look in a real glTF client (docs/gltf.md, "Measured in Blender"): three classic
# materials rendered by Blender's Cycles from the exported file, compared with Shadelab's
# render. Reported as skipped where Blender is not installed (`make look` installs it).
add_test(NAME GltfLookInBlender
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/look/look_small.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:shadelab>)
set_tests_properties(GltfLookInBlender PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE)

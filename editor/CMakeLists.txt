# The shadelab executable: the headless commands (cli/), the editor's session
# (session/: no ImGui, no GL) and, with SHADELAB_GUI, the GLFW/GL editor itself.
file(GLOB SHADELAB_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_library(shadelab_cli STATIC ${SHADELAB_CLI_SOURCES})
target_include_directories(shadelab_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadelab_cli PUBLIC shadelab_core CLI11::CLI11)

add_executable(shadelab main.cpp)
target_link_libraries(shadelab PRIVATE shadelab_cli)

if(SHADELAB_GUI)
  # Document and undo, render worker, thumbnails, autosave, settings, exports:
  # core only, so its tests need no window.
  file(GLOB SHADELAB_SESSION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/session/*.cpp)
  add_library(shadelab_session STATIC ${SHADELAB_SESSION_SOURCES})
  target_include_directories(shadelab_session PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(shadelab_session PUBLIC shadelab_core)

  # The window, the loop and the frame over the session and the panels.
  find_package(glfw3 3.3 REQUIRED)
  find_package(OpenGL REQUIRED)
  file(GLOB SHADELAB_EDITOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  list(REMOVE_ITEM SHADELAB_EDITOR_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
  add_library(shadelab_editor STATIC ${SHADELAB_EDITOR_SOURCES})
  target_include_directories(shadelab_editor PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(shadelab_editor PUBLIC shadelab_session shadelab_ui shadelab_core shadelab_imgui glfw OpenGL::GL)
  target_link_libraries(shadelab PRIVATE shadelab_editor)
  target_compile_definitions(shadelab PRIVATE SHADELAB_HAS_GUI=1)
endif()

# The shadelab executable: the headless command line, and the editor.
file(GLOB SHADELAB_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_library(shadelab_commands STATIC ${SHADELAB_COMMAND_SOURCES})
target_include_directories(shadelab_commands PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadelab_commands PUBLIC shadelab_core CLI11::CLI11)

add_executable(shadelab main.cpp)
target_link_libraries(shadelab PRIVATE shadelab_commands)

if(SHADELAB_GUI)
  # The editor's state, threads, files and undo (everything in editor/ but main.cpp).
  find_package(glfw3 3.3 REQUIRED)
  find_package(OpenGL REQUIRED)
  file(GLOB SHADELAB_EDITOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  list(REMOVE_ITEM SHADELAB_EDITOR_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
  add_library(shadelab_editor STATIC ${SHADELAB_EDITOR_SOURCES})
  target_include_directories(shadelab_editor PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(shadelab_editor PUBLIC shadelab_ui shadelab_core shadelab_imgui glfw OpenGL::GL)
  target_link_libraries(shadelab PRIVATE shadelab_editor)
  target_compile_definitions(shadelab PRIVATE SHADELAB_HAS_GUI=1)
endif()

# The shadelab executable: the command line, and (from the GUI issue) the editor.
file(GLOB SHADELAB_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_library(shadelab_commands STATIC ${SHADELAB_COMMAND_SOURCES})
target_include_directories(shadelab_commands PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadelab_commands PUBLIC shadelab_core CLI11::CLI11)

add_executable(shadelab main.cpp)
target_link_libraries(shadelab PRIVATE shadelab_commands)

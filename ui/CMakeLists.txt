# The ImGui panels: one file per panel, each a function over the model.
# Debian's libimgui.a carries the glfw and opengl3 backends; its headers live in
# /usr/include/imgui (+ backends/), and the font code needs libstb after it.
find_library(SHADELAB_IMGUI_LIBRARY NAMES imgui REQUIRED)
find_library(SHADELAB_STB_LIBRARY NAMES stb REQUIRED)
find_path(SHADELAB_IMGUI_INCLUDE imgui.h PATH_SUFFIXES imgui REQUIRED)
add_library(shadelab_imgui INTERFACE)
target_include_directories(shadelab_imgui SYSTEM INTERFACE ${SHADELAB_IMGUI_INCLUDE} ${SHADELAB_IMGUI_INCLUDE}/backends)
target_link_libraries(shadelab_imgui INTERFACE ${SHADELAB_IMGUI_LIBRARY} ${SHADELAB_STB_LIBRARY})

file(GLOB SHADELAB_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(shadelab_ui STATIC ${SHADELAB_UI_SOURCES})
target_include_directories(shadelab_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadelab_ui PUBLIC shadelab_core shadelab_imgui)

# The OpenImageIO module (core/formats/oiio/): every image format but PNG, and
# text drawing, in a shared module that the core opens with dlopen() on first
# use, so that a program that writes PNG, or no image, starts without
# OpenImageIO's libraries (docs/startup.md). Included by core/CMakeLists.txt.
#
# The core looks for it beside the executable (the build tree: the module is
# built into the folder of the shadelab executable), then in ../lib/shadelab/
# beside it (an installed tree), then where this build put it (the build tree's
# test and benchmark programs, in other folders).
add_library(shadelab_oiio MODULE ${PROJECT_SOURCE_DIR}/core/formats/oiio/oiio_module.cpp)
target_include_directories(shadelab_oiio PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(shadelab_oiio PRIVATE OpenImageIO::OpenImageIO)
set(SHADELAB_OIIO_MODULE_DIR ${PROJECT_BINARY_DIR}/editor)
set_target_properties(shadelab_oiio PROPERTIES
  PREFIX "lib"
  LIBRARY_OUTPUT_DIRECTORY ${SHADELAB_OIIO_MODULE_DIR}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
# Every program that links the core may load the module: build it with the core.
add_dependencies(shadelab_core shadelab_oiio)
set_property(SOURCE ${PROJECT_SOURCE_DIR}/core/formats/oiio_loader.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  SHADELAB_OIIO_BUILD_MODULE="${SHADELAB_OIIO_MODULE_DIR}/libshadelab_oiio.so")

# Installed: the executable in bin/, the module in lib/shadelab/ (the loader's
# ../lib/shadelab/ from bin/; a literal lib/, not a multiarch libdir).
install(TARGETS shadelab_oiio LIBRARY DESTINATION lib/shadelab)

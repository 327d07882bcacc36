# The model and everything that computes, in rooms that use only the rooms
# below them (docs/architecture.md): library > formats > render > shading > model.
# Links no GUI library.
set(SHADELAB_CORE_ROOMS model shading render formats library)
set(SHADELAB_CORE_SOURCES)
foreach(room IN LISTS SHADELAB_CORE_ROOMS)
  file(GLOB room_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${room}/*.cpp)
  list(APPEND SHADELAB_CORE_SOURCES ${room_sources})
endforeach()
add_library(shadelab_core STATIC ${SHADELAB_CORE_SOURCES})
target_include_directories(shadelab_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(shadelab_core PUBLIC SHADELAB_VERSION="${PROJECT_VERSION}")
# The source tree's path reaches the one file that offers it (to a binary still in
# its build tree), so that every other object is the same in any checkout.
set_property(SOURCE library/preset_library.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             SHADELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# PNG through libpng (formats/png_io.cpp); every other image format through
# OpenImageIO, in a module loaded with dlopen() on first use (docs/startup.md).
target_link_libraries(shadelab_core
  PUBLIC glm::glm Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json PNG::PNG tinyobjloader::tinyobjloader_double TinyGLTF::TinyGLTF ${CMAKE_DL_LIBS})
include(${PROJECT_SOURCE_DIR}/cmake/oiio_module.cmake)
# The SoA shading kernel: `omp simd` loops (no OpenMP run time), and no errno or
# trap semantics, so that sqrt and the selects vectorise (docs/BENCHMARKS.md).
set_source_files_properties(shading/illumination_batch.cpp PROPERTIES
  COMPILE_OPTIONS "-fopenmp-simd;-fno-math-errno;-fno-trapping-math")
# The renderer's visibility pass: a span's lanes are an `omp simd` loop.
set_source_files_properties(render/renderer.cpp PROPERTIES COMPILE_OPTIONS "-fopenmp-simd")
# Triangle set-up: no errno, so that llrint is one instruction rather than a call.
set_source_files_properties(render/raster.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno")

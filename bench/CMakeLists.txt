# Benchmarks (issue 7): built in the release preset, run by `make bench`, never by `make test`.
# The scenes read the shipped presets from the source tree.
add_compile_definitions(SHADELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
find_package(benchmark REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

add_library(shadelab_bench_scenes STATIC scenes.cpp)
target_link_libraries(shadelab_bench_scenes PUBLIC shadelab_core)

add_executable(shadelab_bench bench_main.cpp llvmpipe.cpp)
target_link_libraries(shadelab_bench PRIVATE shadelab_bench_scenes benchmark::benchmark PkgConfig::OSMESA)

add_executable(shadelab_peak_memory peak_memory.cpp)
target_link_libraries(shadelab_peak_memory PRIVATE shadelab_bench_scenes)

add_executable(shadelab_profile_frame profile_frame.cpp)
target_link_libraries(shadelab_profile_frame PRIVATE shadelab_bench_scenes)

# The Python package shadelab (docs/python.md): pybind11 modules over core,
# and the pure-Python package around them. The package is assembled in
# ${CMAKE_CURRENT_BINARY_DIR}, so that PYTHONPATH=build/release/python imports it.
#
# Debian's interpreter is the one with numpy and pybind11; a python3 earlier
# on PATH (pyenv) has neither, so /usr/bin/python3 is the default.
# A sanitized module would need the sanitizer's run time preloaded into Python.
if(SHADELAB_SANITIZE OR SHADELAB_TSAN)
  message(STATUS "Sanitized build: the shadelab Python module is not built")
  return()
endif()
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the shadelab module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy QUIET)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT Python3_NumPy_FOUND OR NOT pybind11_FOUND)
  message(STATUS "pybind11, numpy or the Python headers not found: the shadelab Python module is not built "
                 "(apt-get install pybind11-dev python3-dev python3-numpy)")
  return()
endif()

set(SHADELAB_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/shadelab)
# Core is a static library of position-dependent code, as the executables want
# it. The modules link a position-independent build of the same sources, with
# core's own include folders, definitions, libraries and per-file options.
get_target_property(_shadelab_core_sources shadelab_core SOURCES)
add_library(shadelab_core_pic STATIC EXCLUDE_FROM_ALL ${_shadelab_core_sources})
set_target_properties(shadelab_core_pic PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Nothing outside the module calls into it: calls stay direct and inlinable, as in the executables.
target_compile_options(shadelab_core_pic PRIVATE -fno-semantic-interposition)
target_include_directories(shadelab_core_pic PUBLIC $<TARGET_PROPERTY:shadelab_core,INCLUDE_DIRECTORIES>)
target_compile_definitions(shadelab_core_pic PUBLIC $<TARGET_PROPERTY:shadelab_core,COMPILE_DEFINITIONS>)
target_link_libraries(shadelab_core_pic PUBLIC $<TARGET_PROPERTY:shadelab_core,LINK_LIBRARIES>)
# Source-file options are per folder; they are copied once the whole project
# has set them (cmake/install.cmake adds some after this file is read).
function(_shadelab_copy_core_source_properties)
  get_target_property(sources shadelab_core SOURCES)
  foreach(source IN LISTS sources)
    foreach(property COMPILE_OPTIONS COMPILE_DEFINITIONS)
      get_source_file_property(value ${source} DIRECTORY ${PROJECT_SOURCE_DIR}/core ${property})
      if(value)
        set_source_files_properties(${source} DIRECTORY ${PROJECT_SOURCE_DIR}/python PROPERTIES ${property} "${value}")
      endif()
    endforeach()
  endforeach()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL _shadelab_copy_core_source_properties)

# --as-needed: the main module does not load OpenImageIO, which only _files uses.
function(shadelab_python_module name)
  pybind11_add_module(${name} MODULE NO_EXTRAS ${ARGN} ${CMAKE_CURRENT_SOURCE_DIR}/src/arrays.cpp
                      ${CMAKE_CURRENT_SOURCE_DIR}/src/errors.cpp)
  target_link_libraries(${name} PRIVATE shadelab_core_pic)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(${name} PRIVATE -Wl,--as-needed)
  set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SHADELAB_PYTHON_PACKAGE_DIR})
endfunction()

set(_src ${CMAKE_CURRENT_SOURCE_DIR}/src)
shadelab_python_module(_shadelab ${_src}/module.cpp ${_src}/presets.cpp ${_src}/fields.cpp ${_src}/render.cpp
                       ${_src}/images.cpp ${_src}/interchange.cpp ${_src}/library.cpp)
shadelab_python_module(_files ${_src}/files.cpp)

# The pure-Python part, copied beside the modules (again whenever it changes).
set(SHADELAB_PYTHON_FILES __init__.py __init__.pyi py.typed)
foreach(file IN LISTS SHADELAB_PYTHON_FILES)
  configure_file(shadelab/${file} ${SHADELAB_PYTHON_PACKAGE_DIR}/${file} COPYONLY)
endforeach()
add_custom_target(shadelab_python ALL DEPENDS _shadelab _files)

include(${PROJECT_SOURCE_DIR}/cmake/python.cmake)  # the install rules, and SHADELAB_PYTHON_TO_BINDIR
# The folder of the executable, seen from the installed package: the shipped
# presets are then found as the executable finds them (python/src/library.cpp).
target_compile_definitions(_shadelab PRIVATE SHADELAB_PYTHON_TO_BINDIR="${SHADELAB_PYTHON_TO_BINDIR}")

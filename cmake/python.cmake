# Where `cmake --install` (`make install`, and the .deb through CPack) puts the
# Python package: a folder Debian's /usr/bin/python3 searches under the prefix.
# Debian's Python searches lib/python3/dist-packages under /usr (its own
# packages' folder) but lib/python3.X/dist-packages under /usr/local, so the
# folder is chosen when installing, from the prefix: a prefix that is /usr, or
# ends in /usr (CPack installs the package's /usr into a staging folder of that
# name), gets lib/python3/dist-packages; any other (/usr/local, the default)
# gets lib/python3.X/dist-packages, X being the interpreter's minor version.
# -DSHADELAB_PYTHON_PACKAGES_DIR=DIR (relative to the prefix) fixes the folder
# for every prefix instead (docs/python.md, docs/install.md).
include(GNUInstallDirs)
set(SHADELAB_PYTHON_PACKAGES_DIR "" CACHE STRING
    "Where the Python package shadelab is installed, relative to the prefix (empty: chosen from the prefix at install time)")
set(_shadelab_python_debian_dir lib/python3/dist-packages)
set(_shadelab_python_local_dir lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages)
if(SHADELAB_PYTHON_PACKAGES_DIR)
  set(_shadelab_python_dirs ${SHADELAB_PYTHON_PACKAGES_DIR})
  set(_shadelab_python_destination ${SHADELAB_PYTHON_PACKAGES_DIR}/shadelab)
else()
  set(_shadelab_python_dirs ${_shadelab_python_debian_dir} ${_shadelab_python_local_dir})
  install(CODE "
    if(CMAKE_INSTALL_PREFIX MATCHES \"(^|/)usr/?$\")
      set(SHADELAB_PYTHON_DIR ${_shadelab_python_debian_dir})
    else()
      set(SHADELAB_PYTHON_DIR ${_shadelab_python_local_dir})
    endif()")
  # Escaped: the destination is read when installing, after the code above.
  set(_shadelab_python_destination "\${SHADELAB_PYTHON_DIR}/shadelab")
endif()
install(TARGETS _shadelab _files LIBRARY DESTINATION ${_shadelab_python_destination})
install(FILES ${SHADELAB_PYTHON_PACKAGE_DIR}/__init__.py ${SHADELAB_PYTHON_PACKAGE_DIR}/__init__.pyi
        ${SHADELAB_PYTHON_PACKAGE_DIR}/py.typed DESTINATION ${_shadelab_python_destination})

# The folder of the executable, seen from the installed package, compiled into
# the module (python/src/library.cpp finds the shipped presets as the
# executable does). Both folders the install may choose must give the same path.
unset(SHADELAB_PYTHON_TO_BINDIR)
foreach(dir IN LISTS _shadelab_python_dirs)
  file(RELATIVE_PATH _to_bin /${dir}/shadelab /${CMAKE_INSTALL_BINDIR})
  if(DEFINED SHADELAB_PYTHON_TO_BINDIR AND NOT _to_bin STREQUAL SHADELAB_PYTHON_TO_BINDIR)
    message(FATAL_ERROR "The Python package folders ${_shadelab_python_dirs} lie at different depths; "
                        "the module's path to ${CMAKE_INSTALL_BINDIR} would be wrong for one of them")
  endif()
  set(SHADELAB_PYTHON_TO_BINDIR ${_to_bin})
endforeach()

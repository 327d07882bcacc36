# Where `cmake --install` (and so the .deb) puts the Python package: a folder
# Debian's /usr/bin/python3 searches under the /usr prefix. For another prefix,
# configure -DSHADELAB_PYTHON_INSTALL_DIR=lib/python3.11/dist-packages (the
# folder /usr/local's Python searches) or set PYTHONPATH (docs/python.md).
include(GNUInstallDirs)
set(SHADELAB_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where the Python package shadelab is installed, relative to the prefix")
install(TARGETS _shadelab _files LIBRARY DESTINATION ${SHADELAB_PYTHON_INSTALL_DIR}/shadelab)
install(FILES ${SHADELAB_PYTHON_PACKAGE_DIR}/__init__.py ${SHADELAB_PYTHON_PACKAGE_DIR}/__init__.pyi
        ${SHADELAB_PYTHON_PACKAGE_DIR}/py.typed DESTINATION ${SHADELAB_PYTHON_INSTALL_DIR}/shadelab)

# `make deb` (cpack -G DEB in the build folder): a Debian package of what
# cmake/install.cmake installs, under /usr. Its Depends come from
# dpkg-shlibdeps over the executable, not from a hand-kept list (docs/install.md).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME shadelab)
set(CPACK_PACKAGE_VENDOR "The Shadelab authors")
set(CPACK_PACKAGE_CONTACT "Shadelab <dev@shadelab.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Phong / Blinn-Phong material editor with a CPU renderer")
# CPack puts the summary above as the synopsis line and this, each line
# indented by one space, as the extended description.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
  "Shadelab edits materials of the Phong and Blinn-Phong illumination models
(ambient, diffuse and specular reflection, shininess, light attenuation)
with a live preview drawn by its own CPU renderer in flat, Gouraud or Phong
shading. The same renderer runs headless on the command line: it renders
presets to images in batches, manages a library of presets, and imports and
exports glTF 2.0 and Wavefront MTL materials. It ships a library of presets:
the classic OpenGL materials, lighting rigs, and scenes that show the
artifacts of each shading method.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "Shadelab <dev@shadelab.invalid>")
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS OFF)
# Control files with the modes Debian policy asks for (lintian checks them).
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_SOURCE_IGNORE_FILES /build/ /\\.git/ node_modules)
include(CPack)

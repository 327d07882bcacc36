# What `cmake --install` puts where (docs/install.md): the executable, the
# shipped presets, the documents, the generated man pages, the bash completion,
# the desktop entry and the icons. Standard folders come from GNUInstallDirs.
include(GNUInstallDirs)

set(SHADELAB_PACKAGING_DIR ${PROJECT_SOURCE_DIR}/packaging)
set(SHADELAB_PRESETS_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/shadelab/presets)

# The executable finds its presets relative to itself, so that an installed
# prefix can be moved; the source tree is offered only to a binary still in
# this build tree (core/library/preset_library.h).
file(RELATIVE_PATH _shadelab_presets_from_exe /${CMAKE_INSTALL_BINDIR} /${SHADELAB_PRESETS_INSTALL_DIR})
set_property(SOURCE ${PROJECT_SOURCE_DIR}/core/library/preset_library.cpp
  DIRECTORY ${PROJECT_SOURCE_DIR}/core APPEND PROPERTY COMPILE_DEFINITIONS
  SHADELAB_BUILD_DIR="${PROJECT_BINARY_DIR}" SHADELAB_PRESETS_FROM_EXE="${_shadelab_presets_from_exe}")

install(TARGETS shadelab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(category materials rigs artifacts)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/presets/${category} DESTINATION ${SHADELAB_PRESETS_INSTALL_DIR}
          FILES_MATCHING PATTERN "*.json")
endforeach()

file(GLOB _shadelab_docs ${PROJECT_SOURCE_DIR}/docs/*.md)
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${_shadelab_docs} ${PROJECT_SOURCE_DIR}/docs/preset.schema.json
        ${SHADELAB_PACKAGING_DIR}/copyright
        DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}
        FILES_MATCHING PATTERN "*.png")

install(FILES ${SHADELAB_PACKAGING_DIR}/shadelab.bash-completion
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME shadelab)
install(FILES ${SHADELAB_PACKAGING_DIR}/shadelab.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${SHADELAB_PACKAGING_DIR}/shadelab.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)

# Generated at build time from the executable itself, so that they cannot drift
# from it: the man pages (help2man over each subcommand's --help), the PNG icon
# (rendered by shadelab) and the compressed changelog.
set(SHADELAB_GENERATED_DIR ${PROJECT_BINARY_DIR}/packaging)
set(_shadelab_generated)

# One page per subcommand, git-style: shadelab(1), shadelab-render(1), ...
# tests/install/man_pages_test.sh checks that this list names every subcommand.
set(SHADELAB_MAN_COMMANDS render preset import export export-mtl)
find_program(SHADELAB_HELP2MAN help2man)
find_program(SHADELAB_GZIP gzip)
if(SHADELAB_HELP2MAN AND SHADELAB_GZIP)
  set(_man_dir ${SHADELAB_GENERATED_DIR}/man)
  foreach(command "" ${SHADELAB_MAN_COMMANDS})
    if(command STREQUAL "")
      set(page shadelab)
      set(include ${SHADELAB_PACKAGING_DIR}/man/shadelab.h2m)
    else()
      set(page shadelab-${command})
      set(include ${SHADELAB_PACKAGING_DIR}/man/subcommand.h2m)
    endif()
    add_custom_command(OUTPUT ${_man_dir}/${page}.1 ${_man_dir}/${page}.1.gz
      COMMAND ${CMAKE_COMMAND} -E make_directory ${_man_dir}
      COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:shadelab> -DHELP2MAN=${SHADELAB_HELP2MAN} -DGZIP=${SHADELAB_GZIP}
              -DSUBCOMMAND=${command} -DVERSION=${PROJECT_VERSION} -DINCLUDE=${include} -DOUTPUT_DIR=${_man_dir}
              -P ${PROJECT_SOURCE_DIR}/cmake/man_page.cmake
      DEPENDS shadelab ${include} ${PROJECT_SOURCE_DIR}/cmake/man_page.cmake
      COMMENT "Writing the man page ${page}(1) from its --help"
      VERBATIM)
    list(APPEND _shadelab_generated ${_man_dir}/${page}.1.gz)
    install(FILES ${_man_dir}/${page}.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  endforeach()
else()
  message(WARNING "help2man or gzip not found: no man pages are built or installed (make deps installs help2man)")
endif()

add_custom_command(OUTPUT ${SHADELAB_GENERATED_DIR}/shadelab.png
  COMMAND ${CMAKE_COMMAND} -E make_directory ${SHADELAB_GENERATED_DIR}
  COMMAND $<TARGET_FILE:shadelab> render ${SHADELAB_PACKAGING_DIR}/icon.json --size 256 --quiet
          -o ${SHADELAB_GENERATED_DIR}/shadelab.png
  DEPENDS shadelab ${SHADELAB_PACKAGING_DIR}/icon.json
  COMMENT "Rendering the 256x256 icon with shadelab"
  VERBATIM)
list(APPEND _shadelab_generated ${SHADELAB_GENERATED_DIR}/shadelab.png)
install(FILES ${SHADELAB_GENERATED_DIR}/shadelab.png DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/256x256/apps)

if(SHADELAB_GZIP)
  add_custom_command(OUTPUT ${SHADELAB_GENERATED_DIR}/changelog.gz
    COMMAND ${CMAKE_COMMAND} -E make_directory ${SHADELAB_GENERATED_DIR}
    COMMAND ${CMAKE_COMMAND} -E copy ${SHADELAB_PACKAGING_DIR}/changelog ${SHADELAB_GENERATED_DIR}/changelog
    COMMAND ${SHADELAB_GZIP} -9 -n -f ${SHADELAB_GENERATED_DIR}/changelog
    DEPENDS ${SHADELAB_PACKAGING_DIR}/changelog
    VERBATIM)
  list(APPEND _shadelab_generated ${SHADELAB_GENERATED_DIR}/changelog.gz)
  install(FILES ${SHADELAB_GENERATED_DIR}/changelog.gz DESTINATION ${CMAKE_INSTALL_DOCDIR})
endif()

add_custom_target(shadelab_install_data ALL DEPENDS ${_shadelab_generated})

# install.cmake: what `cmake --install BUILD --prefix P` puts where (GNUInstallDirs), and the
# Debian package (CPack's DEB generator; scripts/package builds it). docs/install.md says it to
# users. Included from the top-level CMakeLists.txt after the targets.
#
#   P/bin/autorot
#   P/share/autorot/scenarios/*.json, scenarios/helicopters/, scenarios/lessons/,
#     scenarios/sweeps/ and assets/input/: the data directory the executable finds beside
#     itself (app/cli/cli_find.h: PREFIX/bin -> PREFIX/share/autorot), in the source tree's
#     layout, so that a scenario finds its helicopter beside itself there too
#   P/share/doc/autorot/: README.md, docs/*.md, copyright, changelog.gz
#   P/share/man/man1/autorot.1.gz: `autorot --help-man`, rendered at build time
#   P/share/bash-completion/completions/autorot: `autorot --help-bash`
#   P/share/applications/autorot.desktop, P/share/icons/hicolor/scalable/apps/autorot.svg
install(TARGETS autorot RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

set(autorot_share ${CMAKE_INSTALL_DATADIR}/autorot)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios DESTINATION ${autorot_share}
        FILES_MATCHING PATTERN "*.json")
# The kinds' directories exist even before they hold files (the lessons, the sweep plans).
install(DIRECTORY DESTINATION ${autorot_share}/scenarios/lessons)
install(DIRECTORY DESTINATION ${autorot_share}/scenarios/sweeps)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/input DESTINATION ${autorot_share}/assets
        FILES_MATCHING PATTERN "*.json")

install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}
        FILES_MATCHING PATTERN "*.md")
install(FILES ${PROJECT_SOURCE_DIR}/cmake/debian/copyright DESTINATION ${CMAKE_INSTALL_DOCDIR})

# The manual page and the bash completion, from the executable's own text (app/cli/cli_doc.h),
# so that they never disagree with --help; the changelog compressed as Debian wants it.
set(autorot_gen ${PROJECT_BINARY_DIR}/install)
add_custom_command(
  OUTPUT ${autorot_gen}/autorot.1 ${autorot_gen}/autorot.1.gz ${autorot_gen}/autorot.bash
         ${autorot_gen}/changelog.gz
  COMMAND ${CMAKE_COMMAND} -E make_directory ${autorot_gen}
  COMMAND $<TARGET_FILE:autorot> --help-man > ${autorot_gen}/autorot.1
  COMMAND gzip -9n -c ${autorot_gen}/autorot.1 > ${autorot_gen}/autorot.1.gz
  COMMAND $<TARGET_FILE:autorot> --help-bash > ${autorot_gen}/autorot.bash
  COMMAND gzip -9n -c ${PROJECT_SOURCE_DIR}/cmake/debian/changelog > ${autorot_gen}/changelog.gz
  DEPENDS autorot ${PROJECT_SOURCE_DIR}/cmake/debian/changelog
  COMMENT "autorot: the manual page and the bash completion from --help's text"
  VERBATIM)
add_custom_target(autorot_docs ALL DEPENDS ${autorot_gen}/autorot.1.gz ${autorot_gen}/autorot.bash
                                           ${autorot_gen}/changelog.gz)
install(FILES ${autorot_gen}/autorot.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${autorot_gen}/autorot.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME autorot)
install(FILES ${autorot_gen}/changelog.gz DESTINATION ${CMAKE_INSTALL_DOCDIR})

install(FILES ${PROJECT_SOURCE_DIR}/assets/desktop/autorot.desktop
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${PROJECT_SOURCE_DIR}/assets/desktop/autorot.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)

# The Debian package: `cpack -G DEB` in the build tree (scripts/package). Its dependencies come
# from dpkg-shlibdeps on the executable; it installs under /usr.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME autorot)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "the autorot developers")
# The Maintainer field: -DAUTOROT_PACKAGE_MAINTAINER="Name <address>"; the default is a
# placeholder (docs/install.md).
if(NOT AUTOROT_PACKAGE_MAINTAINER)
  set(AUTOROT_PACKAGE_MAINTAINER "autorot developers <autorot@example.org>")
endif()
set(CPACK_PACKAGE_CONTACT "${AUTOROT_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${AUTOROT_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "simulator of helicopter power failure and the optimal autorotative landing")
# The extended description (CPack puts the summary above it).
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "A pilot-in-the-loop desktop flight simulator of helicopter engine failure: a
trainee flies the autorotation and the flare with a joystick, gamepad or
keyboard beside a ghost helicopter that flies the optimal landing; an
instructor replays flights headless to PNG frames and compares the pilot's
flare with the optimal one; an analyst computes optimal landings, trim and
the height-velocity diagram. The physics is Okuno, Kawachi, Azuma and Saito
(1991), flown in ODE, with the optimal landing solved by IPOPT.")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Beside the libraries dpkg-shlibdeps finds: the HUD's and the figures' font, which cairo asks
# fontconfig for by name (render/hud.c, render/plot/plot_text.c).
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-dejavu-core")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_PACKAGE_DIRECTORY ${PROJECT_BINARY_DIR}/package)
include(CPack)

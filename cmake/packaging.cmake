# The Debian package (scripts/package.sh): the two programs, the sample scans with their
# margins, calibration and licences, the desktop entry, the icon and the project file type.
# CPack packs the existing build: `cmake --install` must not rebuild it, so the build comes
# first (scripts/package.sh) and the install does not depend on `all`.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION share/veneerprep/data)
install(FILES ${PROJECT_SOURCE_DIR}/resources/veneerprep.desktop DESTINATION share/applications)
install(FILES ${PROJECT_SOURCE_DIR}/resources/veneerprep.svg
        DESTINATION share/icons/hicolor/scalable/apps)
install(FILES ${PROJECT_SOURCE_DIR}/resources/veneerprep-mime.xml DESTINATION share/mime/packages
        RENAME veneerprep.xml)
install(FILES ${PROJECT_SOURCE_DIR}/resources/copyright DESTINATION share/doc/veneerprep)

set(VENEERPREP_MAINTAINER "VeneerPrep maintainers <maintainers@veneerprep.invalid>"
    CACHE STRING "The Debian package's Maintainer field")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME veneerprep)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "VeneerPrep")
set(CPACK_PACKAGE_CONTACT ${VENEERPREP_MAINTAINER})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "design veneer tooth preparations and plan the robot's bur path")
string(CONCAT CPACK_PACKAGE_DESCRIPTION
    "VeneerPrep is a dental CAD application: on a 3-D scan of an incisor the dentist\n"
    "marks the margin, chooses the preparation's depth, checks it and plans the layered\n"
    "cutting path that a Dobot Magician robot arm holding the dental handpiece follows.\n"
    "It ships the window (veneerprep), a command-line tool for the same steps\n"
    "(veneerprep-cli) and sample scans.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER ${VENEERPREP_MAINTAINER})
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The freedesktop caches read the new icon, desktop entry and MIME type through their
# dpkg triggers (hicolor-icon-theme, desktop-file-utils, shared-mime-info).
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "shared-mime-info, desktop-file-utils, hicolor-icon-theme")
include(CPack)

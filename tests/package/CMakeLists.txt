# The Debian package: packs the existing build and checks the unpacked package
# (check_package.sh). CPack does not build: the test packs the programs the build made.
find_program(DESKTOP_FILE_VALIDATE desktop-file-validate REQUIRED)
find_program(DPKG_DEB dpkg-deb REQUIRED)
find_program(DPKG_SHLIBDEPS dpkg-shlibdeps REQUIRED)
find_program(UPDATE_MIME_DATABASE update-mime-database REQUIRED)
add_test(NAME package_deb COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_package.sh ${PROJECT_BINARY_DIR}
                                  ${CMAKE_CPACK_COMMAND})
set_tests_properties(package_deb PROPERTIES TIMEOUT 60 LABELS package)

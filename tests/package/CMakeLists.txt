# The Debian package: packs the existing build and checks the unpacked package
# (check_package.sh). It reads the built programs, so it runs after the whole build.
find_program(DESKTOP_FILE_VALIDATE desktop-file-validate REQUIRED)
add_test(NAME package_deb COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_package.sh ${PROJECT_BINARY_DIR})
set_tests_properties(package_deb PROPERTIES TIMEOUT 120 LABELS package)

find_package(GTest REQUIRED)
include(GoogleTest)

# Every test binary sees the bundled scans and the shared data folder.
function(vp_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
  target_compile_definitions(${name} PRIVATE
    VP_DATA_DIR="${VENEERPREP_DATA_DIR}"
    VP_SHARED_DATA_DIR="${VENEERPREP_SHARED_DATA_DIR}"
    VP_TEST_DIR="${PROJECT_SOURCE_DIR}/tests"
    VP_CLI="$<TARGET_FILE:veneerprep-cli>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES
    PROPERTIES SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endfunction()

add_subdirectory(mesh)
add_subdirectory(cli)
add_subdirectory(design)
add_subdirectory(trajectory)
add_subdirectory(robot)
add_subdirectory(ui)
add_subdirectory(simplify)

find_package(CGAL REQUIRED)

# Each benchmark is a plain program printing its figures next to the named peer's.
function(vp_add_bench name)
  add_executable(${name} ${ARGN})
  target_compile_definitions(${name} PRIVATE
    VP_DATA_DIR="${VENEERPREP_DATA_DIR}"
    VP_SHARED_DATA_DIR="${VENEERPREP_SHARED_DATA_DIR}")
endfunction()

vp_add_bench(mesh_load_bench mesh_load_bench.cpp)
target_link_libraries(mesh_load_bench PRIVATE vp_mesh CGAL::CGAL)
# Closest-point throughput against CGAL's AABB tree (CGAL in this one TU).
vp_add_bench(closest_point_bench closest_point_bench.cpp)
target_link_libraries(closest_point_bench PRIVATE vp_mesh CGAL::CGAL)
# Streaming a layer to the simulated Magician (simulated time; no peer: the robot sets the pace).
vp_add_bench(robot_stream_bench robot_stream_bench.cpp)
target_link_libraries(robot_stream_bench PRIVATE vp_robot)
# The whole margin update after one control point moves, per stage.
vp_add_bench(margin_update_bench margin_update_bench.cpp)
target_link_libraries(margin_update_bench PRIVATE vp_design)
# The depth slider: re-offset, repair and wall after a depth change (28k and 456k scans).
vp_add_bench(prepare_bench prepare_bench.cpp)
target_link_libraries(prepare_bench PRIVATE vp_design)
# Bur path planning: surface fit and a planned layer on labial windows of the scans (no peer).
vp_add_bench(trajectory_plan_bench trajectory_plan_bench.cpp)
target_include_directories(trajectory_plan_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/trajectory)
target_link_libraries(trajectory_plan_bench PRIVATE vp_trajectory vp_robot)
# Viewport frames per second, headless (OSMesa); the peer re-uploads the mesh every frame.
vp_add_bench(render_fps_bench render_fps_bench.cpp)
target_link_libraries(render_fps_bench PRIVATE vp_render_osmesa)
# The window's live margin and depth updates, to the frame drawn; the peer is the core call.
find_package(Qt5 5.15 REQUIRED COMPONENTS Test)
vp_add_bench(window_update_bench window_update_bench.cpp)
target_link_libraries(window_update_bench PRIVATE vp_ui Qt5::Test)
# Quadric simplification against CGAL and, when installed, meshoptimizer (CGAL in this one TU).
vp_add_bench(simplify_bench simplify_bench.cpp)
target_link_libraries(simplify_bench PRIVATE vp_mesh CGAL::CGAL)
# Eigen inside CGAL's Garland–Heckbert policies trips a false maybe-uninitialized warning.
target_compile_options(simplify_bench PRIVATE -Wno-maybe-uninitialized)
find_package(meshoptimizer QUIET)
if(meshoptimizer_FOUND)
  target_link_libraries(simplify_bench PRIVATE meshoptimizer::meshoptimizer)
  target_compile_definitions(simplify_bench PRIVATE VP_HAVE_MESHOPTIMIZER)
endif()
# The Check step's colour map and pointer depth against the depth slider's update.
vp_add_bench(check_step_bench check_step_bench.cpp)
target_link_libraries(check_step_bench PRIVATE vp_design)
# Project files by scan path and with the scan embedded; the peer reads and writes the STL alone.
vp_add_bench(project_file_bench project_file_bench.cpp)
target_link_libraries(project_file_bench PRIVATE vp_app)
# The cut simulation against CGAL's corefinement and OpenVDB's level sets (each in its own TU).
# Debian's FindOpenVDB.cmake also demands Boost.Iostreams' CMake files, which the library does
# not need to link: the header and the two shared libraries are found directly.
find_path(OPENVDB_INCLUDE_DIR openvdb/openvdb.h REQUIRED)
find_library(OPENVDB_LIBRARY openvdb REQUIRED)
find_library(TBB_LIBRARY tbb REQUIRED)
vp_add_bench(simulate_bench simulate_bench.cpp simulate_bench_cgal.cpp simulate_bench_vdb.cpp)
target_include_directories(simulate_bench SYSTEM PRIVATE ${OPENVDB_INCLUDE_DIR})
target_link_libraries(simulate_bench PRIVATE vp_verify CGAL::CGAL ${OPENVDB_LIBRARY} ${TBB_LIBRARY})
# Registration of the scan of the cut tooth against Open3D's FPFH + RANSAC + ICP (Open3D in its
# own TU and in this target alone); the after-scan is made as the verify tests make it.
# Its CMake file accepts only an exact version: the version is checked here instead.
find_package(Open3D REQUIRED)
if(Open3D_VERSION VERSION_LESS 0.16)
  message(FATAL_ERROR "compare_bench needs Open3D 0.16 or later, found ${Open3D_VERSION}")
endif()
vp_add_bench(compare_bench compare_bench.cpp compare_bench_open3d.cpp)
target_include_directories(compare_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/verify)
target_link_libraries(compare_bench PRIVATE vp_verify Open3D::Open3D)

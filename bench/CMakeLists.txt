find_package(CGAL REQUIRED)

# Closest-point throughput against CGAL's AABB tree (CGAL in this one TU).
add_executable(bench_closest_point closest_point_bench.cpp)
target_link_libraries(bench_closest_point PRIVATE vp_mesh CGAL::CGAL)
target_compile_definitions(bench_closest_point PRIVATE
  VENEERPREP_SHARED_DATA_DIR="${VENEERPREP_SHARED_DATA_DIR}")

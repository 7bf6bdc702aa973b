add_library(vp_mesh STATIC
  adjacency.cpp
  bspline_basis.cpp
  checksum.cpp
  closest_point.cpp
  collapse_quadric.cpp
  collapse_queue.cpp
  edge_collapser.cpp
  face_vertices.cpp
  hausdorff.cpp
  mesh_io.cpp
  mesh_parsing.cpp
  mesh_report.cpp
  obj_io.cpp
  geodesic_distance.cpp
  ply_io.cpp
  ray_cast.cpp
  segment_distance.cpp
  self_intersection.cpp
  simplification.cpp
  spatial_order.cpp
  spline_knots.cpp
  stl_io.cpp
  tooth_frame.cpp
  triangle_mesh.cpp
  weld.cpp
)
target_include_directories(vp_mesh PUBLIC ${PROJECT_SOURCE_DIR}/src)
find_package(CGAL REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(NETTLE REQUIRED IMPORTED_TARGET nettle)
# CGAL is used privately, in self_intersection.cpp, hausdorff.cpp and ray_cast.cpp only;
# Nettle's SHA-256 in checksum.cpp only.
target_link_libraries(vp_mesh PUBLIC Eigen3::Eigen PRIVATE CGAL::CGAL PkgConfig::NETTLE)

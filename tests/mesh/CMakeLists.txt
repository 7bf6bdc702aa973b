find_package(nlohmann_json 3 REQUIRED)

vp_add_test(test_mesh
  test_adjacency.cpp
  test_bspline_basis.cpp
  test_checksum.cpp
  test_closest_point.cpp
  test_geodesic_distance.cpp
  test_face_vertices.cpp
  test_mesh_io.cpp
  test_ray_cast.cpp
  test_real_scans.cpp
  test_segment_distance.cpp
  test_self_intersection.cpp
  test_spline_knots.cpp
  test_tooth_frame.cpp
  test_weld.cpp
)
target_link_libraries(test_mesh PRIVATE vp_mesh vp_test_meshes nlohmann_json::nlohmann_json)

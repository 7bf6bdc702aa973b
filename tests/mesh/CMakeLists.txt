vp_add_test(test_mesh
  test_adjacency.cpp
  test_closest_point.cpp
)
target_link_libraries(test_mesh PRIVATE vp_mesh)

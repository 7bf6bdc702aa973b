vp_add_test(test_mesh
  test_adjacency.cpp
)
target_link_libraries(test_mesh PRIVATE vp_mesh)

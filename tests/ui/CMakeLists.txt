# Viewport tests. test_ui_render draws through OSMesa (no display needed).
vp_add_test(test_ui_render
  mesh_queries.cpp
  test_picking.cpp
)
target_link_libraries(test_ui_render PRIVATE vp_render_osmesa)
target_include_directories(test_ui_render PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

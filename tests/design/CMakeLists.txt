find_package(nlohmann_json 3 REQUIRED)

# The geometric rule behind the example margins in data/, shared by the tests and the tool
# that writes them.
add_library(vp_labial_window STATIC labial_window.cpp)
target_link_libraries(vp_labial_window PUBLIC vp_mesh PRIVATE vp_test_meshes nlohmann_json::nlohmann_json)

add_executable(make_example_margins make_example_margins.cpp)
target_link_libraries(make_example_margins PRIVATE vp_labial_window vp_design)

vp_add_test(test_design
  test_closed_bspline.cpp
  test_example_margins.cpp
  test_margin_input.cpp
  test_margin_proposal.cpp
  test_margin_shape.cpp
  test_number_text.cpp
  test_segmentation.cpp
  test_tooth_number.cpp
)
target_link_libraries(test_design PRIVATE vp_design vp_labial_window vp_test_meshes)
target_link_libraries(test_design PRIVATE nlohmann_json::nlohmann_json)

# The preparation model (offset, border repair, wall, layers); CGAL checks in one TU.
find_package(CGAL REQUIRED)
vp_add_test(test_preparation
  cgal_checks.cpp
  scan_fixtures.cpp
  test_depth_profile.cpp
  test_enamel_reserve.cpp
  test_insertion_axis.cpp
  test_margin_distance.cpp
  test_margin_loops.cpp
  test_margin_wall_angle.cpp
  test_offset_border.cpp
  test_prepare_cli.cpp
  test_preparation.cpp
  test_cross_section.cpp
  test_prepare_progress.cpp
  test_removed_depth.cpp
  test_undercuts.cpp
  test_vertex_normals.cpp
)
target_link_libraries(test_preparation PRIVATE vp_design vp_labial_window vp_test_meshes CGAL::CGAL
  nlohmann_json::nlohmann_json)

add_library(vp_design STATIC
  closed_bspline.cpp
  cross_section.cpp
  depth_profile.cpp
  enamel_reserve.cpp
  insertion_axis.cpp
  margin_chord_split.cpp
  margin_cut.cpp
  margin_distance.cpp
  margin_line.cpp
  margin_loops.cpp
  margin_points.cpp
  margin_proposal.cpp
  margin_shape.cpp
  margin_wall_angle.cpp
  offset_border.cpp
  preparation.cpp
  preparation_check.cpp
  preparation_report.cpp
  removed_depth.cpp
  segmentation.cpp
  tooth_number.cpp
  tooth_surface.cpp
  undercuts.cpp
  vertex_normals.cpp
)
target_include_directories(vp_design PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vp_design PUBLIC vp_mesh)

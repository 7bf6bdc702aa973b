add_library(vp_design STATIC
  closed_bspline.cpp
  margin_cut.cpp
  margin_line.cpp
  margin_points.cpp
  segmentation.cpp
  tooth_surface.cpp
)
target_include_directories(vp_design PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vp_design PUBLIC vp_mesh)

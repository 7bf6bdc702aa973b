add_library(vp_trajectory STATIC
  bspline_basis.cpp
  curve_fitting.cpp
  nurbs_curve.cpp
  nurbs_surface.cpp
  surface_fitting.cpp
)
target_include_directories(vp_trajectory PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vp_trajectory PUBLIC vp_mesh Eigen3::Eigen)

vp_add_test(test_trajectory
  test_bspline_basis.cpp
  test_nurbs_curve.cpp
  test_nurbs_surface.cpp
  test_curve_fitting.cpp
  test_surface_fitting.cpp
  test_registration.cpp
)
target_link_libraries(test_trajectory PRIVATE vp_trajectory)

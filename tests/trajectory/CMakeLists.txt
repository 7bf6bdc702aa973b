vp_add_test(test_trajectory
  test_nurbs_curve.cpp
  test_nurbs_surface.cpp
  test_curve_fitting.cpp
  test_surface_fitting.cpp
  test_registration.cpp
  test_calibration_check.cpp
  test_accuracy.cpp
  test_bur_path.cpp
  test_feature_points.cpp
  test_plan_real_scans.cpp
  test_plan_preparations.cpp
  test_plan_dense_scan.cpp
  test_scanned_layer.cpp
  test_raw_layer_figures.cpp
  test_plan_command.cpp
  test_layer_time_estimate.cpp
  test_robot_frame.cpp
  test_design_scorecard.cpp
  test_insertion_approach.cpp
)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(test_trajectory PRIVATE vp_trajectory nlohmann_json::nlohmann_json)
# The robot module only to check that what the planner writes is what the robot reads.
target_link_libraries(test_trajectory PRIVATE vp_robot)
add_dependencies(test_trajectory veneerprep-cli)

find_package(nlohmann_json 3 REQUIRED)
find_package(Boost REQUIRED)

add_library(vp_trajectory STATIC
  accuracy.cpp
  axial_passes.cpp
  ball_end_bur.cpp
  calibration.cpp
  calibration_check.cpp
  curve_fitting.cpp
  design_scorecard.cpp
  feature_points.cpp
  layer_planning.cpp
  local_quadric.cpp
  margin_pass.cpp
  nurbs_curve.cpp
  nurbs_surface.cpp
  path_checks.cpp
  point_table.cpp
  raw_layer_figures.cpp
  rest_pass.cpp
  scanned_layer.cpp
  preparation_path.cpp
  rigid_registration.cpp
  robot_frame.cpp
  surface_distance.cpp
  surface_fitting.cpp
  tool_path.cpp
  tool_path_planning.cpp
  trajectory_csv.cpp
  trajectory_io.cpp
)
target_include_directories(vp_trajectory PUBLIC ${PROJECT_SOURCE_DIR}/src)
# nlohmann_json is public: trajectory_io.h hands out the per-layer checks as JSON.
target_link_libraries(vp_trajectory PUBLIC vp_design vp_mesh Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE Boost::headers)

# The application model (vp_app): the design the window edits, project files, the plan step's
# core calls, the robot session and the sending of layers, the report. No Qt and no GL: the
# window's widgets show it and forward the dentist's actions, the CLI uses the same calls, and
# its tests need no display.
find_package(nlohmann_json 3 REQUIRED)

add_library(vp_app STATIC
  after_cut_comparison.cpp
  autosave_files.cpp
  base64.cpp
  calibration_table.cpp
  check_standing.cpp
  cut_simulation.cpp
  design_document.cpp
  design_report.cpp
  edit_history.cpp
  layer_preparation.cpp
  margin_point_list.cpp
  preparation_plan.cpp
  project_file.cpp
  report_contents.cpp
  robot_run.cpp
  run_record.cpp
  robot_session.cpp
  scorecard_text.cpp
  tooth_design.cpp
)
target_include_directories(vp_app PUBLIC ${PROJECT_SOURCE_DIR}/src
                                  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vp_app PUBLIC vp_design vp_trajectory vp_robot vp_verify
                             PRIVATE nlohmann_json::nlohmann_json)

# The application model's tests, without a display, one file per class: project files
# (test_project_file), the report's HTML (test_design_report), the design document, its edit
# history, the layer run, the window's design (test_tooth_design), the report's contents and the
# scorecard figures it shares with the window, the calibration table, how a path check stands
# against its limit, the sending of layers on the simulated robot (test_robot_run), the cut
# simulation of a plan (test_app_cut_simulation), the planning run the window and the CLI share
# (test_app_preparation_plan) and the comparison of the scan of the cut tooth with its
# prediction and its saved record (test_app_after_cut_comparison).
find_package(nlohmann_json 3 REQUIRED)

vp_add_test(test_app_project test_project_file.cpp test_design_report.cpp)
target_link_libraries(test_app_project PRIVATE vp_app nlohmann_json::nlohmann_json)

vp_add_test(test_app_model test_autosave_files.cpp test_calibration_table.cpp
  test_check_standing.cpp test_design_document.cpp test_edit_history.cpp test_layer_preparation.cpp
  test_report_contents.cpp test_scorecard_text.cpp test_tooth_design.cpp)
target_link_libraries(test_app_model PRIVATE vp_app)

vp_add_test(test_app_robot_run test_robot_run.cpp)
target_link_libraries(test_app_robot_run PRIVATE vp_app)

vp_add_test(test_app_cut_simulation test_cut_simulation.cpp)
target_link_libraries(test_app_cut_simulation PRIVATE vp_app)

vp_add_test(test_app_preparation_plan test_preparation_plan.cpp)
target_link_libraries(test_app_preparation_plan PRIVATE vp_app)

vp_add_test(test_app_after_cut_comparison test_after_cut_comparison.cpp)
target_link_libraries(test_app_after_cut_comparison PRIVATE vp_app)
target_include_directories(test_app_after_cut_comparison PRIVATE ${PROJECT_SOURCE_DIR}/tests/verify)

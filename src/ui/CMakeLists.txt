# The window (Qt 5 Widgets; Qt's QOpenGLWidget makes the context, the renderer draws into it).
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets Concurrent)
add_library(vp_ui STATIC
  check_panel.cpp
  colour_legend.cpp
  cross_section_view.cpp
  import_panel.cpp
  autosave.cpp
  report_pdf.cpp
  case_fields_dialog.cpp
  main_window.cpp
  pointer_readout.cpp
  pointer_rest.cpp
  main_window_design.cpp
  main_window_files.cpp
  main_window_steps.cpp
  main_window_guidance.cpp
  main_window_workflow.cpp
  main_window_verify.cpp
  status_line.cpp
  step_dock.cpp
  step_list.cpp
  table_cells.cpp
  edit_gesture.cpp
  guidance_panel.cpp
  margin_panel.cpp
  margin_proposal_panel.cpp
  margin_points_model.cpp
  measure_panel.cpp
  measure_tools.cpp
  plan_panel.cpp
  robot_panel.cpp
  robot_panel_calibration.cpp
  simulated_cut_panel.cpp
  depth_panel.cpp
  recent_files.cpp
  render_panel.cpp
  tooth_question.cpp
  user_messages.cpp
  path_display.cpp
  path_legend.cpp
  plane_handle.cpp
  verify_panel.cpp
  viewport_widget.cpp
  viewport_annotations.cpp
  viewport_widget_detail.cpp
  viewport_widget_labels.cpp
  viewport_widget_mouse.cpp
  viewport_widget_path.cpp
)
set_target_properties(vp_ui PROPERTIES AUTOMOC ON)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(vp_ui PUBLIC vp_app vp_render vp_design vp_trajectory vp_robot Qt5::Widgets
                            Qt5::Concurrent PRIVATE nlohmann_json::nlohmann_json)

add_executable(veneerprep main.cpp)
target_link_libraries(veneerprep PRIVATE vp_ui)
target_compile_definitions(veneerprep PRIVATE VP_DATA_DIR="${VENEERPREP_DATA_DIR}"
  VP_BUNDLED_SCAN_NAME="incisor_cbct_openfulljaw_p26_fdi11.stl")
install(TARGETS veneerprep RUNTIME DESTINATION bin)

# The viewport: vp_render (OpenGL 3.3 core renderer, camera, tooth views, PNG; no Qt, no GL
# library: functions come through the context's get-proc-address), vp_render_osmesa (the
# headless context) and the window (Qt 5 Widgets).
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

set(shader_dir ${PROJECT_SOURCE_DIR}/resources/shaders)
set(shaders background.frag composite.frag face_index.geom fullscreen.vert lighting.glsl line.frag
            line.vert
            mesh.frag mesh.vert peel_blend.frag pick.frag solid.frag solid.vert)
list(TRANSFORM shaders PREPEND ${shader_dir}/ OUTPUT_VARIABLE shader_files)
list(JOIN shaders "," shaders_joined)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/shader_sources.cpp
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${shader_dir} "-DSHADERS=${shaders_joined}"
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/shader_sources.cpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${shader_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding shaders"
  VERBATIM)

add_library(vp_render STATIC
  camera.cpp
  colour_ramp.cpp
  gl_functions.cpp
  gl_program.cpp
  image.cpp
  margin_picking.cpp
  overlay_shapes.cpp
  renderer.cpp
  tooth_views.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/shader_sources.cpp
)
target_include_directories(vp_render PUBLIC ${PROJECT_SOURCE_DIR}/src
                                     PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vp_render PUBLIC vp_mesh PRIVATE PNG::PNG)

add_library(vp_render_osmesa STATIC offscreen_context.cpp)
target_link_libraries(vp_render_osmesa PUBLIC vp_render PRIVATE PkgConfig::OSMESA)

# The window (Qt 5 Widgets; Qt's QOpenGLWidget makes the context, the renderer draws into it).
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets Concurrent)
add_library(vp_ui STATIC
  check_panel.cpp
  cross_section_view.cpp
  import_panel.cpp
  autosave.cpp
  base64.cpp
  design_report.cpp
  report_pdf.cpp
  main_window.cpp
  pointer_readout.cpp
  main_window_workflow.cpp
  status_line.cpp
  step_dock.cpp
  margin_points_model.cpp
  measure_panel.cpp
  plan_panel.cpp
  preparation_plan.cpp
  robot_panel.cpp
  robot_session.cpp
  depth_panel.cpp
  project_file.cpp
  recent_files.cpp
  render_panel.cpp
  tooth_design.cpp
  tooth_question.cpp
  user_messages.cpp
  viewport_widget.cpp
)
set_target_properties(vp_ui PROPERTIES AUTOMOC ON)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(vp_ui PUBLIC vp_render vp_design vp_trajectory vp_robot Qt5::Widgets
                            Qt5::Concurrent PRIVATE nlohmann_json::nlohmann_json)

add_executable(veneerprep main.cpp)
target_link_libraries(veneerprep PRIVATE vp_ui)
target_compile_definitions(veneerprep PRIVATE VP_DATA_DIR="${VENEERPREP_DATA_DIR}"
  VP_BUNDLED_SCAN_NAME="incisor_cbct_openfulljaw_p26_fdi11.stl")
install(TARGETS veneerprep RUNTIME DESTINATION bin)

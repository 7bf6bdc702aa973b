# Viewport tests. test_ui_render draws through OSMesa (no display needed; the renderer's tests
# without OpenGL are in tests/render); test_ui_window drives the window and needs an X display
# (scripts/test.sh runs ctest under xvfb-run), otherwise its tests skip.
find_package(nlohmann_json 3 REQUIRED)

# Brute-force reference geometry shared by the render and window tests.
add_library(vp_ui_test_support STATIC mesh_queries.cpp)
target_link_libraries(vp_ui_test_support PUBLIC vp_render vp_test_meshes)
target_include_directories(vp_ui_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

vp_add_test(test_ui_render
  image_compare.cpp
  scenes.cpp
  test_cli_render.cpp
  test_colour_map.cpp
  test_interaction_detail.cpp
  test_picking.cpp
  test_screenshots.cpp
  test_transparency.cpp
)
target_link_libraries(test_ui_render PRIVATE vp_render_osmesa vp_ui_test_support
                                             nlohmann_json::nlohmann_json)
add_dependencies(test_ui_render veneerprep-cli)

find_package(Qt5 5.15 REQUIRED COMPONENTS Gui Test)
# The report's PDF pages read back through poppler (pdftotext, pdfimages, pdftoppm); headless.
add_library(vp_pdf_layout STATIC pdf_layout.cpp)
target_link_libraries(vp_pdf_layout PUBLIC Qt5::Gui GTest::gtest)
target_include_directories(vp_pdf_layout PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
vp_add_test(test_ui_report_pdf test_report_pdf.cpp)
target_link_libraries(test_ui_report_pdf PRIVATE vp_ui vp_pdf_layout)
vp_add_test(test_ui_window SHOWS_WINDOWS test_window.cpp test_window_path.cpp image_compare.cpp)
target_link_libraries(test_ui_window PRIVATE vp_ui vp_ui_test_support Qt5::Test)
target_compile_definitions(test_ui_window PRIVATE VP_WINDOW="$<TARGET_FILE:veneerprep>")
add_dependencies(test_ui_window veneerprep)

# The step list, the step the window opens on, the Robot step's status, the Plan step's limits.
vp_add_test(test_ui_window_layout SHOWS_WINDOWS test_window_layout.cpp)
target_link_libraries(test_ui_window_layout PRIVATE vp_ui Qt5::Test)
vp_add_test(test_ui_window_steps SHOWS_WINDOWS test_window_steps.cpp)
target_link_libraries(test_ui_window_steps PRIVATE vp_ui vp_ui_test_support Qt5::Test)
# The tooth number: from the file name, the import question, --tooth (runs the window binary).
vp_add_test(test_ui_window_tooth SHOWS_WINDOWS test_window_tooth.cpp)
target_link_libraries(test_ui_window_tooth PRIVATE vp_ui Qt5::Test nlohmann_json::nlohmann_json)
target_compile_definitions(test_ui_window_tooth PRIVATE VP_WINDOW="$<TARGET_FILE:veneerprep>")
add_dependencies(test_ui_window_tooth veneerprep)
vp_add_test(test_ui_workflow SHOWS_WINDOWS test_workflow.cpp)
target_link_libraries(test_ui_workflow PRIVATE vp_ui vp_ui_test_support Qt5::Test)
# Project files in the window, undo, autosave, recent files, the report and the Robot step's
# calibration (the window tests need a display; the project file itself: tests/app).
vp_add_test(test_ui_project SHOWS_WINDOWS test_window_project.cpp test_window_calibration.cpp)
target_link_libraries(test_ui_project PRIVATE vp_ui Qt5::Test nlohmann_json::nlohmann_json)
# The record a project keeps (plan, calibration, measurements, runs) and its report's pages.
vp_add_test(test_ui_record SHOWS_WINDOWS test_window_record.cpp)
target_link_libraries(test_ui_record PRIVATE vp_ui vp_pdf_layout Qt5::Test)
# The Robot step on the simulated robot: after a stop, homing, the bur at the read-back pose.
vp_add_test(test_ui_robot SHOWS_WINDOWS test_window_robot.cpp)
target_link_libraries(test_ui_robot PRIVATE vp_ui Qt5::Test)
# The Check step's simulated cut: the map, figures and preview, the marks and the send question.
vp_add_test(test_ui_window_simulation SHOWS_WINDOWS test_window_simulation.cpp)
target_link_libraries(test_ui_window_simulation PRIVATE vp_ui Qt5::Test)
# The margin step's proposal and the check step's guidance (insertion axis, undercuts, enamel,
# scorecard).
vp_add_test(test_ui_guidance SHOWS_WINDOWS test_window_guidance.cpp)
target_link_libraries(test_ui_guidance PRIVATE vp_ui Qt5::Test nlohmann_json::nlohmann_json)
# The Measure step's tools on the model: distance, depth, wall angle, clip, section, feature points.
vp_add_test(test_ui_measure_tools SHOWS_WINDOWS test_ui_measure_tools.cpp)
target_link_libraries(test_ui_measure_tools PRIVATE vp_ui vp_ui_test_support Qt5::Test)
# The Verify step: the scan of the cut tooth (made from the planned layer, tests/verify's
# after-cut scans) imported, fitted, mapped and refused; pairs clicked on both scans; its touch-up
# sent on the simulated robot; the project keeping it; the simulated cut's prediction beside it.
vp_add_test(test_ui_verify SHOWS_WINDOWS test_ui_verify.cpp)
target_link_libraries(test_ui_verify PRIVATE vp_ui vp_ui_test_support Qt5::Test)
target_include_directories(test_ui_verify PRIVATE ${PROJECT_SOURCE_DIR}/tests/verify)

vp_add_test(test_verify
  test_marching_tetrahedra.cpp
  test_material_model.cpp
  test_cut_deviation.cpp
  test_cut_preview.cpp
  test_simulate_command.cpp
  test_scan_registration.cpp
  test_surface_patch.cpp
  test_after_cut_deviation.cpp
  test_touch_up.cpp
  test_after_scan_import.cpp
  test_compare_command.cpp
  test_simulate_then_compare.cpp
  simulated_cut.cpp
)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(test_verify PRIVATE vp_verify nlohmann_json::nlohmann_json)
add_dependencies(test_verify veneerprep-cli)

vp_add_test(test_verify
  test_marching_tetrahedra.cpp
  test_material_model.cpp
  test_cut_deviation.cpp
  test_cut_preview.cpp
  test_simulate_command.cpp
)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(test_verify PRIVATE vp_verify nlohmann_json::nlohmann_json)
add_dependencies(test_verify veneerprep-cli)

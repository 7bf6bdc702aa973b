find_package(nlohmann_json 3 REQUIRED)

add_executable(veneerprep-cli
  accuracy_command.cpp
  args.cpp
  features_command.cpp
  info_command.cpp
  main.cpp
  plan_command.cpp
  prepare_command.cpp
  robot_command.cpp
  segment_command.cpp
  headless_scene.cpp
  pick_command.cpp
  render_command.cpp
)
target_link_libraries(veneerprep-cli PRIVATE vp_mesh nlohmann_json::nlohmann_json)
target_link_libraries(veneerprep-cli PRIVATE vp_design)
target_link_libraries(veneerprep-cli PRIVATE vp_trajectory)
target_link_libraries(veneerprep-cli PRIVATE vp_robot)
target_link_libraries(veneerprep-cli PRIVATE vp_design)
target_link_libraries(veneerprep-cli PRIVATE vp_render_osmesa)

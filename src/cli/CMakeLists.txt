find_package(nlohmann_json 3 REQUIRED)

add_executable(veneerprep-cli
  accuracy_command.cpp
  args.cpp
  check_command.cpp
  compare_command.cpp
  design_options.cpp
  deviation_json.cpp
  features_command.cpp
  headless_scene.cpp
  info_command.cpp
  main.cpp
  pick_command.cpp
  plan_command.cpp
  prepare_command.cpp
  propose_margin_command.cpp
  render_command.cpp
  robot_command.cpp
  segment_command.cpp
  simplify_command.cpp
  simulate_command.cpp
  undercuts_command.cpp
)
# The CLI renders through OSMesa only: it must never link libGL as well.
target_link_libraries(veneerprep-cli PRIVATE
  vp_mesh vp_design vp_trajectory vp_verify vp_robot vp_app vp_render_osmesa nlohmann_json::nlohmann_json)
install(TARGETS veneerprep-cli RUNTIME DESTINATION bin)

find_package(nlohmann_json 3 REQUIRED)

add_executable(veneerprep-cli
  args.cpp
  info_command.cpp
  main.cpp
)
target_link_libraries(veneerprep-cli PRIVATE vp_mesh nlohmann_json::nlohmann_json)

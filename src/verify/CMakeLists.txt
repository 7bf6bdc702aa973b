# The cut simulation: the tooth's material model, the bur's removal along the path and the
# deviation of the result from the design (docs/method.md §24–25, §35–36). Above trajectory;
# no Qt.
find_package(Threads REQUIRED)
add_library(vp_verify STATIC
  marching_tetrahedra.cpp
  cut_deviation.cpp
  cut_preview.cpp
  block_map.cpp
  material_model.cpp
  swept_bur.cpp
)
target_include_directories(vp_verify PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vp_verify PUBLIC vp_trajectory vp_design vp_mesh Eigen3::Eigen Threads::Threads)

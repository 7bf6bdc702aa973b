# The renderer: vp_render (OpenGL 3.3 core renderer, camera, tooth views, PNG; no Qt, no GL
# library: functions come through the context's get-proc-address) and vp_render_osmesa (the
# headless context of the CLI, tests and benchmarks; the window hands it Qt's instead).
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

set(shader_dir ${PROJECT_SOURCE_DIR}/resources/shaders)
set(shaders background.frag composite.frag face_index.geom fullscreen.vert lighting.glsl line.frag
            line.vert moving_lighting.geom moving_mesh.frag
            mesh.frag mesh.vert peel_blend.frag pick.frag solid.frag solid.vert surface_colour.glsl)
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
  interaction_detail.cpp
  margin_picking.cpp
  overlay_shapes.cpp
  renderer.cpp
  renderer_geometry.cpp
  renderer_interaction.cpp
  renderer_passes.cpp
  renderer_picking.cpp
  renderer_targets.cpp
  renderer_transparency.cpp
  tooth_views.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/shader_sources.cpp
)
target_include_directories(vp_render PUBLIC ${PROJECT_SOURCE_DIR}/src
                                     PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vp_render PUBLIC vp_mesh PRIVATE PNG::PNG)

add_library(vp_render_osmesa STATIC offscreen_context.cpp)
target_link_libraries(vp_render_osmesa PUBLIC vp_render PRIVATE PkgConfig::OSMESA)


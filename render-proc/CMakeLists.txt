# render-proc: the 3D renderer process. rig_render is the library (scene assembly, meshes,
# cameras, interpolation, GL renderer, inputs); main.cc is thin.
# Depends on: lcmtypes, Eigen, OpenGL (glvnd libOpenGL + EGL), SDL2, stb (header only),
# rig_transport (SafeDecode, the session roster, signed envelopes) and Dear ImGui for the HUD
# (Debian libimgui-dev; only its OpenGL3 back end is used, which loads GL itself, so the HUD
# works in the EGL headless context as in the SDL2 window).
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(SDL2 REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_path(STB_INCLUDE_DIR stb/stb_image_write.h REQUIRED)

add_library(rig_render STATIC
  render/app.cc
  render/camera.cc
  render/crane_mesh.cc
  render/decode_or_reject.cc
  render/frame_log.cc
  render/gl_context.cc
  render/hud.cc
  render/hud_overlay.cc
  render/interpolation.cc
  render/lcm_input.cc
  render/log_player.cc
  render/mesh.cc
  render/options.cc
  render/renderer.cc
  render/scene_cache.cc
  render/screenshot.cc
  render/site_feed.cc)
target_include_directories(rig_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(rig_render PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(rig_render
  PUBLIC lcmtypes Eigen3::Eigen PkgConfig::LCM rig_transport
  PRIVATE OpenGL::OpenGL OpenGL::EGL SDL2::SDL2 PkgConfig::IMGUI ${CMAKE_DL_LIBS})
target_compile_definitions(rig_render PRIVATE RIG_RENDER_HAVE_TRANSPORT=1)

add_executable(render-proc main.cc)
target_link_libraries(render-proc PRIVATE rig_render)

# Writes a small LCM log (scene + 5 s of world states) for tests and benchmarks.
add_executable(make-test-log tools/make_test_log.cc tools/test_scene.cc)
target_include_directories(make-test-log PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(make-test-log PRIVATE lcmtypes Eigen3::Eigen PkgConfig::LCM)

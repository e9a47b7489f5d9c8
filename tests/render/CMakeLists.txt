# render-proc tests: unit tests of the rig_render library (no GL context needed) and an
# end-to-end screenshot test that runs make-test-log and render-proc --headless (EGL
# surfaceless, Mesa llvmpipe) and checks the pixels.
find_path(RENDER_TEST_STB_DIR stb/stb_image.h REQUIRED)

rig_add_test(render_interpolation_test SOURCES interpolation_test.cc LIBS rig_render)
rig_add_test(render_camera_test SOURCES camera_test.cc LIBS rig_render)
rig_add_test(render_mesh_test SOURCES mesh_test.cc LIBS rig_render)
rig_add_test(render_scene_cache_test SOURCES scene_cache_test.cc LIBS rig_render)
rig_add_test(render_decode_test SOURCES decode_test.cc LIBS rig_render)
rig_add_test(render_hud_test SOURCES hud_test.cc LIBS rig_render)
rig_add_test(render_steel_detail_test SOURCES steel_detail_test.cc LIBS rig_render)

rig_add_test(render_screenshot_test SOURCES screenshot_test.cc LIBS rig_render)
target_include_directories(render_screenshot_test PRIVATE ${RENDER_TEST_STB_DIR})
add_dependencies(render_screenshot_test render-proc make-test-log)
target_compile_definitions(render_screenshot_test PRIVATE
  RENDER_PROC_BIN="$<TARGET_FILE:render-proc>"
  MAKE_TEST_LOG_BIN="$<TARGET_FILE:make-test-log>"
  RENDER_TEST_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")

# The HUD in headless screenshots (panel, paused banner, --no-hud), at the launcher's station size.
rig_add_test(render_hud_screenshot_test SOURCES hud_screenshot_test.cc LABELS stations)
target_include_directories(render_hud_screenshot_test PRIVATE ${RENDER_TEST_STB_DIR})
add_dependencies(render_hud_screenshot_test render-proc make-test-log)
target_compile_definitions(render_hud_screenshot_test PRIVATE
  RENDER_PROC_BIN="$<TARGET_FILE:render-proc>"
  MAKE_TEST_LOG_BIN="$<TARGET_FILE:make-test-log>"
  RENDER_TEST_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")

# render-proc --frame-log: writer / reader, and one parseable line per frame of a headless replay.
rig_add_test(render_frame_log_test SOURCES frame_log_test.cc LIBS rig_render)
add_dependencies(render_frame_log_test render-proc make-test-log)
target_compile_definitions(render_frame_log_test PRIVATE
  RENDER_PROC_BIN="$<TARGET_FILE:render-proc>"
  MAKE_TEST_LOG_BIN="$<TARGET_FILE:make-test-log>"
  RENDER_TEST_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")

rig_add_test(render_live_test SOURCES live_test.cc LIBS lcmtypes PkgConfig::LCM rig_transport)
add_dependencies(render_live_test render-proc make-test-log)
target_compile_definitions(render_live_test PRIVATE
  RENDER_PROC_BIN="$<TARGET_FILE:render-proc>"
  MAKE_TEST_LOG_BIN="$<TARGET_FILE:make-test-log>"
  RENDER_TEST_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")

# make-test-log's frame against the physics frame, where rig_physics is built.
if(TARGET rig_physics)
  rig_add_test(render_test_scene_test
    SOURCES test_scene_test.cc ${PROJECT_SOURCE_DIR}/render-proc/tools/test_scene.cc
    LIBS rig_physics lcmtypes Eigen3::Eigen)
  target_include_directories(render_test_scene_test PRIVATE ${PROJECT_SOURCE_DIR}/render-proc)
  target_compile_definitions(render_test_scene_test PRIVATE
    RENDER_TEST_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
endif()

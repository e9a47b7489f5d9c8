# Micro-benchmarks (Google Benchmark). Results and the commands that made them: RESULTS.md.
# None is in the default build (no test needs one): each bench script builds what it runs, and
# by hand `cmake --build build --target NAME`.
add_executable(broad_phase_bench broad_phase_bench.cc)
target_link_libraries(broad_phase_bench PRIVATE rig_config benchmark::benchmark)
target_compile_definitions(broad_phase_bench PRIVATE RIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Step time of the full tailing rig (both cranes, ropes, load, contacts, steel) per scene and
# broad phase; reads configs/ under RIG_SOURCE_DIR (override: --rig_source_dir=PATH).
add_executable(rig_step_bench rig_step_bench.cc)
target_link_libraries(rig_step_bench PRIVATE rig_config benchmark::benchmark)
target_compile_definitions(rig_step_bench PRIVATE RIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Input -> physics -> world_state latency of a running physics-proc, and the raw LCM round trip
# as its baseline; run by bench/latency_bench.sh in a private network namespace. With render-proc
# frame logs also input -> pixel (bench/pixel_latency_bench.sh); the frame log reader is compiled
# in from render-proc/ (no GL), so the probe builds without RIG_BUILD_GUI as well.
add_executable(latency_probe latency_probe.cc ${PROJECT_SOURCE_DIR}/render-proc/render/frame_log.cc)
target_include_directories(latency_probe PRIVATE ${PROJECT_SOURCE_DIR}/render-proc)
target_link_libraries(latency_probe PRIVATE rig_transport lcmtypes)
# --drive keys (end to end through a console window's keyboard) needs XTEST (libxtst-dev).
find_package(X11)
if(X11_XTest_FOUND)
  target_link_libraries(latency_probe PRIVATE X11::Xtst X11::X11)
  target_compile_definitions(latency_probe PRIVATE RIG_PROBE_XTEST)
endif()

# Cost of signing and verifying messages (libsodium), next to plain encoding and decoding.
add_executable(signing_bench signing_bench.cc)
target_link_libraries(signing_bench PRIVATE physics_proc_lib rig_transport benchmark::benchmark)
target_compile_definitions(signing_bench PRIVATE RIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# world_state publish -> receive latency, plain and signed in one run (private namespace).
add_executable(signed_latency signed_latency.cc)
target_link_libraries(signed_latency PRIVATE physics_proc_lib rig_transport)
target_compile_definitions(signed_latency PRIVATE RIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

set_target_properties(broad_phase_bench rig_step_bench latency_probe signing_bench signed_latency
                      PROPERTIES EXCLUDE_FROM_ALL TRUE)

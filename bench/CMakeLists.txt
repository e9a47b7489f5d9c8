# Micro-benchmarks (Google Benchmark). Results and the commands that made them: RESULTS.md.
add_executable(broad_phase_bench broad_phase_bench.cc)
target_link_libraries(broad_phase_bench PRIVATE rig_physics benchmark::benchmark)

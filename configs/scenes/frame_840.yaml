# Partly built steel frame (paper Table 2 scene 1: 840 structural elements).
# Scenes 1-3 are one 12 x 7 bay (96 m x 56 m), 10 storey building at three stages of erection:
# 840 of its 2910 members, erected storey by storey (columns, then beams along x, then along y).
# The lift area around the world origin (x -40..35 m, y -20..20 m) stays clear of steel.
# tests/physics/steel_scene_test.cc and bench/broad_phase_bench.cc hard-code these numbers.
steel_frame:
  origin_m: [40.0, 30.0, 0.0]
  bays_x: 12
  bays_y: 7
  storeys: 10
  bay_x_m: 8.0
  bay_y_m: 8.0
  storey_height_m: 4.0
  column: {depth_m: 0.4, width_m: 0.4}
  beam: {depth_m: 0.5, width_m: 0.25}
  element_count: 840

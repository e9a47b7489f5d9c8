# Partly built steel frame, ten times the paper's Table 2 scene 3 (26,820 structural elements):
# a 40 x 20 bay (320 m x 160 m), 11 storey building, 26820 of its 27731 members erected. A stress
# scene for the broad phase; it extends from the same corner in +x and +y only.
# The lift area around the world origin (x -40..35 m, y -20..20 m) stays clear of steel.
# tests/physics/steel_scene_test.cc and bench/broad_phase_bench.cc hard-code these numbers.
steel_frame:
  origin_m: [40.0, 30.0, 0.0]
  bays_x: 40
  bays_y: 20
  storeys: 11
  bay_x_m: 8.0
  bay_y_m: 8.0
  storey_height_m: 4.0
  column: {depth_m: 0.4, width_m: 0.4}
  beam: {depth_m: 0.5, width_m: 0.25}
  element_count: 26820

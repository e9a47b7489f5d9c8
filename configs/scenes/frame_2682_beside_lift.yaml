# The frame of frame_2682.yaml moved beside the lift: its first row of columns (y = 2.45 m,
# faces at y = 2.25 m) touches the side of the 4.5 m vessel lying along x, and the lift runs along
# that row: the shell brushes the columns at x = -12, -4 and 4 m as it rises, and the tail
# crane's hook, rope and boom work 1.6-2.2 m from the members (the frame ends at x = 4 m, short
# of the main spreader). A lift inside the frame, with steel contacts active, for the step
# benchmark and for clearance training; configs/tailing_lift_beside_frame.yaml uses it.
steel_frame:
  origin_m: [-92.0, 2.45, 0.0]
  bays_x: 12
  bays_y: 7
  storeys: 10
  bay_x_m: 8.0
  bay_y_m: 8.0
  storey_height_m: 4.0
  column: {depth_m: 0.4, width_m: 0.4}
  beam: {depth_m: 0.5, width_m: 0.25}
  element_count: 2682

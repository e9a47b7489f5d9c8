# The shipped tailing lift (tailing_lift.yaml) beside a partly built frame: the vessel's shell
# brushes a row of columns as it rises and the tail crane works 1.6-2.2 m from the steel
# (scenes/frame_2682_beside_lift.yaml). The same plan completes; the clearances and the steel
# contacts are what it is for.
scenario:
  name: tailing-lift-120t-beside-frame
  scene: scenes/frame_2682_beside_lift.yaml
  sim:
    dt_s: 0.001
    rope_pieces: 10
    guard_joint_error_m: 0.05
    # Timber saddles and grout: stiffness about 1e8 N/m, damping ratio about 0.7 on the load:
    # k = erp / (cfm dt), c = (1 - erp) / cfm.
    contact_erp: 0.02
    contact_cfm: 2.0e-7
  # Control safety of the session (defaults shown): one e-stop holds both cranes while they share
  # the vessel; a crane's rigging is released only while its slings carry at most 5 % of the
  # vessel's weight; the LMI blocks load-raising motions of a crane that breaks the tandem rule
  # (tandem_factor x hook load over its chart) while both carry the vessel.
  safety: {e_stop_holds_shared_load: true, release_max_load_share: 0.05, tandem_block: true}
  # Clearance warnings (defaults shown): the least distance of the load, each hook, rope and boom
  # to the steel and to the other crane, measured at 100 Hz, searched out to watch_m; amber within
  # warning_m, an alarm within alarm_m.
  clearance: {watch_m: 20.0, warning_m: 3.0, alarm_m: 1.0, period_s: 0.01}
  wind:
    speed_m_s: 0.0
    direction_deg: 90.0
  load:
    name: vessel
    mass_kg: 120000.0
    length_m: 30.0
    diameter_m: 4.5
    cog_m: [0.0, 0.0, 0.0]          # load frame: z along the axis, tail -> top
    position_m: [0.0, 0.0, 3.25]    # cylinder centre, lying on the saddles (top at z = 1 m)
    heading_deg: 0.0
    tilt_deg: 0.0
    drag_coefficient: 0.8
    lugs:
      - {name: top-left, position_m: [0.0, -2.55, 13.5]}   # trunnions at the shell sides
      - {name: top-right, position_m: [0.0, 2.55, 13.5]}
      - {name: tail, position_m: [-3.25, 0.0, -14.0]}      # tailing lug on a 1 m stand-off, facing up
  saddles:
    - {center_m: [-9.0, 0.0, 0.5], size_m: [1.0, 3.0, 1.0]}
    - {center_m: [9.0, 0.0, 0.5], size_m: [1.0, 3.0, 1.0]}
  foundation:
    center_m: [17.243, -10.285, 0.5]  # below the main boom tip slewed 40 deg left
    size_m: [6.0, 6.0, 1.0]
  cranes:
    - name: main
      geometry: {x0_m: 29.5, y0_m: 0.0, z0_m: 0.0, theta1_deg: 0.0, d1_m: 3.0, a2_m: -1.5, d3_m: 0.0,
                 boom_length_m: 60.0, track_length_m: 11.0, track_gauge_m: 9.0}
      axes:
        travel: {min_m: -5.0, max_m: 5.0, max_speed_m_s: 0.2, max_accel_m_s2: 0.1}
        slew: {min_deg: -180.0, max_deg: 180.0, max_speed_deg_s: 1.0, max_accel_deg_s2: 0.2}
        luff: {min_boom_angle_deg: 30.0, max_boom_angle_deg: 85.0, max_speed_deg_s: 0.5, max_accel_deg_s2: 0.2}
        hoist: {min_m: 2.0, max_m: 80.0, max_speed_m_s: 0.15, max_accel_m_s2: 0.1}
      hook_block_mass_kg: 5000.0
      rope_mass_kg_per_m: 30.0        # all falls of the hoist line together
      # 600 t class crawler, 60 m main boom: [working radius m, gross capacity t]
      load_chart_t: [[8, 400], [10, 350], [12, 300], [14, 260], [16, 230], [18, 200], [20, 180],
                     [24, 150], [28, 125], [32, 105], [36, 90], [40, 78], [44, 68], [48, 60], [52, 52]]
      # Load moment indicator (defaults shown). It judges the rope tension at the tip averaged
      # over the last filter_window_s (0 = the raw tension of each step); warns from warn_pct and
      # blocks load-moment-raising motions from block_pct of the chart; each clears only below its
      # release (warn_release_pct, release_pct; default 3 below its threshold), so the rope
      # unloading while the hoist brakes cannot clear a block. Outside the chart's radius range
      # the crane is not rated: blocked whatever the load.
      lmi: {warn_pct: 90.0, warn_release_pct: 87.0, block_pct: 100.0, release_pct: 97.0,
            filter_window_s: 2.0, tandem_factor: 1.2}
      rigging:
        hook_block_size_m: [1.2, 1.0, 2.0]
        spreader_length_m: 5.1
        spreader_mass_kg: 6000.0
        spreader_section_m: 0.6
        sling_length_m: 4.0
        lugs: [top-left, top-right]
      initial: {travel_m: 0.0, slew_deg: auto, boom_angle_deg: auto, rope_length_m: auto}
    - name: tail
      geometry: {x0_m: -26.0, y0_m: 0.0, z0_m: 0.0, theta1_deg: 0.0, d1_m: 3.0, a2_m: -1.5, d3_m: 0.0,
                 boom_length_m: 40.0, track_length_m: 9.0, track_gauge_m: 7.0}
      axes:
        travel: {min_m: -2.0, max_m: 35.0, max_speed_m_s: 0.25, max_accel_m_s2: 0.1}
        slew: {min_deg: -360.0, max_deg: 360.0, max_speed_deg_s: 1.0, max_accel_deg_s2: 0.2}
        luff: {min_boom_angle_deg: 30.0, max_boom_angle_deg: 85.0, max_speed_deg_s: 0.5, max_accel_deg_s2: 0.2}
        hoist: {min_m: 2.0, max_m: 60.0, max_speed_m_s: 0.15, max_accel_m_s2: 0.1}
      hook_block_mass_kg: 3000.0
      rope_mass_kg_per_m: 15.0
      # 300 t class crawler, 40 m boom
      load_chart_t: [[6, 200], [8, 160], [10, 130], [12, 110], [14, 95], [16, 82], [18, 72], [20, 63],
                     [24, 50], [28, 40], [32, 32]]
      lmi: {warn_pct: 90.0, warn_release_pct: 87.0, block_pct: 100.0, release_pct: 97.0,
            filter_window_s: 2.0, tandem_factor: 1.2}
      rigging:
        hook_block_size_m: [1.0, 0.8, 1.6]
        sling_length_m: 3.0
        lugs: [tail]
      initial: {travel_m: 0.0, slew_deg: auto, boom_angle_deg: auto, rope_length_m: auto}

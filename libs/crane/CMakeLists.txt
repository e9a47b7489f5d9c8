# rig_crane: closed-form crane manipulation model (DH kinematics, axis control, load chart, LMI).
# Depends on Eigen only: no ODE, no LCM.
add_library(rig_crane STATIC
  axis_control.cc
  crane_params.cc
  dh.cc
  kinematics.cc
  lmi.cc
  load_chart.cc)
target_include_directories(rig_crane PUBLIC ${PROJECT_SOURCE_DIR}/libs)
target_link_libraries(rig_crane PUBLIC Eigen3::Eigen)

add_library(untangle_solver STATIC
  broad_phase.cc
  certify.cc
  clearance_bound.cc
  clip_smoothness.cc
  constraints.cc
  energy.cc
  pair_lanes.cc
  interpolate.cc
  interpolation_route.cc
  key_pose.cc
  output_motion.cc
  path_metrics.cc
  pin_hold.cc
  polyline.cc
  pose_drag.cc
  repair.cc
  repair_keys.cc
  repair_pull.cc
  repair_reroute.cc
  repair_smooth.cc
  separate.cc
  smooth.cc
  smooth_relax.cc
  smoother.cc
  unfold.cc)
target_include_directories(untangle_solver PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(untangle_solver PUBLIC untangle_rig)
target_compile_options(untangle_solver PRIVATE ${UNTANGLE_WARNINGS})

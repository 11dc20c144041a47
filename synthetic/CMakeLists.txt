# synthetic/: the synthetic worlds (people moving, a camera rig), synthetic detectors with
# documented error models, and the synthetic part backends of the edge's bootstrapping
# (target tcap_synthetic). Above edge and fusion: tests, benchmarks, the demo and the
# simulation nodes (orchestration/sim) link it; the product nodes never do.
add_library(tcap_synthetic
  arm_ik.cc
  body.cc
  detector.cc
  hand_shapes.cc
  motion.cc
  part_detectors.cc
  rig.cc
  rig_args.cc
  synthetic_part_backends.cc
  total_motion.cc
  total_rig_args.cc
  total_world.cc
  world.cc)
target_include_directories(tcap_synthetic PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(tcap_synthetic PUBLIC tcap_common tcap_edge PRIVATE fmt::fmt)

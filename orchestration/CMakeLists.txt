# orchestration/: the tcap command-line tool by job (target tcap_orchestration):
#   cli/      the `tcap` entry point and the one-shot commands (models, calibrate, calibration,
#             detect, eval, export, render, report, view)
#   process/  recorded runs in one process: `tcap process`, `tcap replay`
#   cluster/  a rig of node processes from its config: run, supervise, monitor, render
#             deployment files (configs/ holds the shipped configs)
#   bench/    `tcap bench ...`: benchmarks that print figures
# and the node executables, each a library of its own:
#   nodes/    the product nodes tcap-edge and tcap-fusion
#   sim/      the simulation nodes tcap-edge-sim and tcap-fusion-sim (synthetic worlds)
add_subdirectory(nodes)
add_subdirectory(sim)

add_library(tcap_orchestration
  bench/bench_association.cc
  bench/bench_association_grid.cc
  bench/bench_detectors.cc
  bench/bench_feedback.cc
  bench/bench_hands.cc
  bench/bench_interaction.cc
  bench/bench_process.cc
  bench/bench_total.cc
  bench/bench_transport.cc
  cli/calibrate_board.cc
  cli/calibrate_command.cc
  cli/calibrate_extrinsics.cc
  cli/calibrate_intrinsics.cc
  cli/calibration_check.cc
  cli/calibration_command.cc
  cli/cli.cc
  cli/detect_command.cc
  cli/eval_shelf.cc
  cli/export_command.cc
  cli/models_command.cc
  cli/render_command.cc
  cli/report_command.cc
  cli/security_command.cc
  cli/view_command.cc
  cluster/cluster_config.cc
  cluster/cluster_losses.cc
  cluster/cluster_render.cc
  cluster/cluster_run.cc
  cluster/monitor.cc
  cluster/recorded_rig.cc
  cluster/supervisor.cc
  process/camera_inputs.cc
  process/process_command.cc
  process/progress.cc
  process/recorded_sequence.cc
  process/replay.cc
  process/run_manifest.cc
  security/documents.cc
  security/pki.cc
  security/security_init.cc)
target_include_directories(tcap_orchestration PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(tcap_orchestration
  PUBLIC tcap_node_commands tcap_sim_nodes tcap_recording tcap_fusion tcap_edge tcap_synthetic tcap_eval
         tcap_model_import tcap_calibration tcap_export tcap_viewer tcap_common
  PRIVATE CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json yaml-cpp)

add_executable(tcap cli/main.cc)
target_link_libraries(tcap PRIVATE tcap_orchestration CLI11::CLI11)

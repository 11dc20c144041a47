# orchestration/nodes: the product nodes' commands and executables, tcap-edge and
# tcap-fusion (target tcap_node_commands). They link no synthetic or evaluation code
# (tests/orchestration/nodes/product_link_test.sh checks the binaries' symbols). The edge
# and fusion commands are separate files so that tcap-fusion does not pull in the edge's
# capture and network stack (OpenCV videoio pulls FFmpeg and ~200 libraries, one of which
# breaks civetweb's /metrics threads).
add_library(tcap_node_commands
  camera_edge_setup.cc
  dds_args.cc
  edge_command.cc
  fusion_command.cc
  node_flags.cc
  option_checks.cc
  summary_table.cc)
target_include_directories(tcap_node_commands PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(tcap_node_commands PUBLIC tcap_edge_node tcap_fusion_node CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt)

add_executable(tcap-edge edge_main.cc)
target_link_libraries(tcap-edge PRIVATE tcap_node_commands)
add_executable(tcap-fusion fusion_main.cc)
target_link_libraries(tcap-fusion PRIVATE tcap_node_commands)

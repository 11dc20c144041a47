# orchestration/sim: the simulation nodes tcap-edge-sim and tcap-fusion-sim: the node
# commands over the synthetic worlds (target tcap_sim_nodes), for tests, benchmarks, the
# demo and synthetic cluster configs. The product nodes (orchestration/nodes) do not link it.
add_library(tcap_sim_nodes simulated_rig.cc)
target_link_libraries(tcap_sim_nodes PUBLIC tcap_node_commands tcap_synthetic CLI11::CLI11)

add_executable(tcap-edge-sim edge_sim_main.cc)
target_link_libraries(tcap-edge-sim PRIVATE tcap_sim_nodes)
add_executable(tcap-fusion-sim fusion_sim_main.cc)
target_link_libraries(tcap-fusion-sim PRIVATE tcap_sim_nodes)

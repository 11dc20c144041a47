# edge/node: the edge node (target tcap_edge_node): the edge's per-frame pipeline behind DDS.
add_library(tcap_edge_node
  edge_node.cc
  edge_parts.cc
  edge_pipeline.cc)
target_link_libraries(tcap_edge_node PUBLIC tcap_edge tcap_dds)

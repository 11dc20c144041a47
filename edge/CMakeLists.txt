# edge/: frame sources, detectors and RoI bootstrapping for the per-camera edge process.
# tcap_edge: the plain libraries (header-only so far); tcap_edge_node: the DDS node.
add_library(tcap_edge INTERFACE)
target_include_directories(tcap_edge INTERFACE ${CMAKE_SOURCE_DIR})
target_link_libraries(tcap_edge INTERFACE tcap_common)

file(GLOB TCAP_EDGE_NODE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/node/*.cc)
add_library(tcap_edge_node ${TCAP_EDGE_NODE_SOURCES})
target_link_libraries(tcap_edge_node PUBLIC tcap_edge tcap_dds)

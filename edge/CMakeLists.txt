# edge/: frame sources, detectors and RoI bootstrapping for the per-camera edge process.
# tcap_edge: the plain libraries (bootstrapping, backends); tcap_edge_node: the DDS node.
file(GLOB_RECURSE TCAP_EDGE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER TCAP_EDGE_SOURCES EXCLUDE REGEX ".*/edge/node/.*")
add_library(tcap_edge ${TCAP_EDGE_SOURCES})
target_include_directories(tcap_edge PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(tcap_edge PUBLIC tcap_common)

file(GLOB TCAP_EDGE_NODE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/node/*.cc)
add_library(tcap_edge_node ${TCAP_EDGE_NODE_SOURCES})
target_link_libraries(tcap_edge_node PUBLIC tcap_edge tcap_dds)

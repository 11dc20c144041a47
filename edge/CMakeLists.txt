# edge/: frame sources, detectors and RoI bootstrapping for the per-camera edge process
# (issues 3, 5, 7). Header-only until those land.
add_library(tcap_edge INTERFACE)
target_include_directories(tcap_edge INTERFACE ${CMAKE_SOURCE_DIR})
target_link_libraries(tcap_edge INTERFACE tcap_common)

# eval/: benchmark scoring (target tcap_eval): Shelf PCP and its ground truth, matching
# tracked people to truth. Used by `tcap eval`, the benches and the tests; the product nodes
# never link it.
add_library(tcap_eval
  hungarian.cc
  shelf_convert.cc
  shelf_gt_io.cc
  shelf_pcp.cc
  shelf_report.cc
  track_matching.cc)
target_include_directories(tcap_eval PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(tcap_eval PUBLIC tcap_common tcap_fusion PRIVATE nlohmann_json::nlohmann_json fmt::fmt)

# fusion/node: the fusion node (target tcap_fusion_node): the same algorithms behind DDS,
# with the recording writer, the live calibration check (calibration/check) and the
# Prometheus health exporter.
# prometheus-cpp (Debian's prometheus-cpp-dev): the health exporter's /metrics endpoint.
if(NOT TARGET prometheus-cpp::pull)
  find_package(prometheus-cpp CONFIG REQUIRED)
endif()
add_library(tcap_fusion_node
  check_worker.cc
  fit_worker.cc
  frame_accounting.cc
  fusion_endpoints.cc
  fusion_loop.cc
  fusion_loop_report.cc
  fusion_node.cc
  health_exporter.cc)
target_link_libraries(tcap_fusion_node PUBLIC tcap_fusion tcap_calibration tcap_dds tcap_recording tcap_viewer PRIVATE tcap_export
  prometheus-cpp::pull)

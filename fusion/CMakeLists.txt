# fusion/: 4D association, tracking, two-stage fitting (Ceres), output writers. Plain algorithms: no DDS here.
file(GLOB_RECURSE TCAP_FUSION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER TCAP_FUSION_SOURCES EXCLUDE REGEX ".*/fusion/node/.*")
# The wire <-> OccupancyMap conversion needs DDS types: it goes with the node library.
list(FILTER TCAP_FUSION_SOURCES EXCLUDE REGEX ".*/fusion/feedback/mask_message\\.cc$")
add_library(tcap_fusion ${TCAP_FUSION_SOURCES})
target_include_directories(tcap_fusion PUBLIC ${CMAKE_SOURCE_DIR})
# OpenCV core and imgproc are public: the overlay drawing (fusion/output/overlay_*.h) draws on
# cv::Mat and the quality report's plots are cv::Mat (fusion/quality/quality_plots.h);
# imgcodecs writes them as PNG. Never videoio here (see orchestration/edge_command.cc):
# video I/O stays in orchestration.
target_link_libraries(tcap_fusion PUBLIC tcap_common Ceres::ceres opencv_core opencv_imgproc
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt opencv_imgcodecs)
# OpenEXR (Debian's libopenexr-dev, 3.x): the visibility mask dumps (fusion/feedback/mask_exr.h).
find_package(OpenEXR CONFIG REQUIRED)
target_link_libraries(tcap_fusion PRIVATE OpenEXR::OpenEXR)

# The fusion node: the same algorithms behind DDS.
file(GLOB TCAP_FUSION_NODE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/node/*.cc)
add_library(tcap_fusion_node ${TCAP_FUSION_NODE_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/feedback/mask_message.cc)
# prometheus-cpp (Debian's prometheus-cpp-dev): the health exporter's /metrics endpoint.
if(NOT TARGET prometheus-cpp::pull)
  find_package(prometheus-cpp CONFIG REQUIRED)
endif()
target_link_libraries(tcap_fusion_node PUBLIC tcap_fusion tcap_dds tcap_recording PRIVATE prometheus-cpp::pull)

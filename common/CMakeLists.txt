# common/: geometry, skeleton layouts, dataset I/O, synthetic world, metrics.
file(GLOB_RECURSE TCAP_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(tcap_common ${TCAP_COMMON_SOURCES})
target_include_directories(tcap_common PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(tcap_common
  PUBLIC Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json opencv_core opencv_imgproc opencv_calib3d fmt::fmt)

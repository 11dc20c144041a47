# edge/: frame sources, detectors and RoI bootstrapping for the per-camera edge process.
# tcap_edge: the plain libraries (bootstrapping, backends); tcap_edge_node: the DDS node.
file(GLOB_RECURSE TCAP_EDGE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER TCAP_EDGE_SOURCES EXCLUDE REGEX ".*/edge/node/.*")
add_library(tcap_edge ${TCAP_EDGE_SOURCES})
target_include_directories(tcap_edge PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(tcap_edge PUBLIC tcap_common)
# Frame sources (edge/capture) hand out cv::Mat frames; the face backend runs dlib (libdlib-dev).
find_package(dlib CONFIG REQUIRED)
target_link_libraries(tcap_edge PUBLIC opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio PRIVATE dlib::dlib)
# The network backends (edge/detectors) run imported ONNX models on OpenCV DNN.
target_link_libraries(tcap_edge PUBLIC opencv_dnn)

file(GLOB TCAP_EDGE_NODE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/node/*.cc)
add_library(tcap_edge_node ${TCAP_EDGE_NODE_SOURCES})
target_link_libraries(tcap_edge_node PUBLIC tcap_edge tcap_dds)

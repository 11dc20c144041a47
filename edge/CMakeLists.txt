# edge/: frame sources, detectors (backends) and RoI bootstrapping for the per-camera edge
# process (target tcap_edge, plain libraries); the DDS node is edge/node (tcap_edge_node).
find_package(dlib CONFIG REQUIRED)
add_library(tcap_edge
  bootstrap/double_check_nms.cc
  bootstrap/local_association.cc
  bootstrap/part_bootstrapper.cc
  bootstrap/part_scores.cc
  bootstrap/regressed_hand.cc
  bootstrap/roi_alpha.cc
  camera/camera_detection_source.cc
  camera/camera_part_source.cc
  capture/camera_device_source.cc
  capture/frame_fit.cc
  capture/frame_source.cc
  capture/image_sequence_source.cc
  capture/offset_frame_source.cc
  capture/synchronized_frame_reader.cc
  capture/video_file_source.cc
  detectors/crop_transform.cc
  detectors/dlib_face_detector.cc
  detectors/hand_backends.cc
  detectors/hand_landmark_keypoints.cc
  detectors/hand_landmark_network.cc
  detectors/hand_landmark_regressor.cc
  detectors/hand_pose_fit.cc
  detectors/hand_tracking.cc
  detectors/image_detector.cc
  detectors/layout_conversion.cc
  detectors/movenet_body_detector.cc
  detectors/movenet_decoder.cc
  detectors/network_model.cc
  detectors/palm_decoder.cc
  detectors/palm_hand_detector.cc
  detectors/person_rois.cc
  detectors/search_schedule.cc)
target_include_directories(tcap_edge PUBLIC ${CMAKE_SOURCE_DIR})
# Frame sources (edge/capture) hand out cv::Mat frames; the face backend runs dlib
# (libdlib-dev); the network backends (edge/detectors) run imported ONNX models on OpenCV DNN.
target_link_libraries(tcap_edge
  PUBLIC tcap_common opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio opencv_dnn
  PRIVATE dlib::dlib)

add_subdirectory(node)

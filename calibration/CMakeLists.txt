# calibration/: making a rig's calibration from what it films (target tcap_calibration):
# board/ the printed boards (checkerboard, ChArUco) and finding them in images,
# check/ whether the rig still fits what it films (a camera that moved), extrinsics/
# camera poses from the filmed people or a board (OpenCV calib3d, Ceres), intrinsics/ K and
# distortion from board views (OpenCV calib3d), sync/ the frame offsets between cameras
# from the people's motion. Plain algorithms (data in, data out); the `tcap calibrate`
# and `tcap calibration check` commands are in orchestration/cli.
add_library(tcap_calibration
  board/board.cc
  board/charuco.cc
  check/calibration_checker.cc
  check/check_options.cc
  check/check_sequence.cc
  check/leave_one_out.cc
  check/shift_onset.cc
  extrinsics/extrinsics_from_board.cc
  extrinsics/extrinsics_from_people.cc
  extrinsics/person_matching.cc
  extrinsics/pose_graph.cc
  extrinsics/rig_bundle_adjustment.cc
  extrinsics/rig_comparison.cc
  extrinsics/world_frame.cc
  intrinsics/intrinsic_calibration.cc
  sync/frame_offsets.cc)
target_include_directories(tcap_calibration PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(tcap_calibration PUBLIC tcap_common tcap_fusion opencv_core PRIVATE opencv_imgproc opencv_calib3d opencv_aruco Ceres::ceres fmt::fmt)

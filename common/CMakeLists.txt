# common/: only what the edge and fusion sides both use (target tcap_common): geometry
# (cameras, rays, triangulation, image boxes, rotations), skeleton layouts, calibration and
# dataset I/O, the body model, occupancy maps, label rendering and latency statistics.
# The DDS layer (common/dds -> tcap_dds) and recordings (common/recording -> tcap_recording)
# are libraries of their own so that the algorithms never link a transport or protobuf.
find_package(ZLIB REQUIRED)
# Calibration files: pugixml (Qualisys XML) is linked statically and toml++ is used
# header-only (io/calibration_toml.cc), so the binaries need neither at run time.
find_package(pugixml REQUIRED)
find_path(TOMLPLUSPLUS_INCLUDE_DIR toml++/toml.h REQUIRED)
# OpenEXR (Debian's libopenexr-dev, 3.x): the visibility mask dumps (occupancy/mask_exr.h).
find_package(OpenEXR CONFIG REQUIRED)
add_library(tcap_common
  body_model/body_model.cc
  body_model/builtin_face.cc
  body_model/builtin_hand.cc
  body_model/builtin_mesh.cc
  body_model/builtin_model.cc
  body_model/builtin_skeleton.cc
  body_model/model_point_evaluator.cc
  body_model/npy_format.cc
  body_model/npz_reader.cc
  body_model/smplx_file.cc
  body_model/smplx_layout.cc
  geometry/camera.cc
  geometry/pixel_box.cc
  geometry/ray.cc
  geometry/rotation.cc
  geometry/triangulation.cc
  io/calibration_io.cc
  io/calibration_qualisys.cc
  io/calibration_toml.cc
  io/camera_ranges.cc
  io/detection_io.cc
  io/host_port.cc
  io/http_access.cc
  io/io_util.cc
  io/json_util.cc
  io/keypoints3d_io.cc
  io/nesting_guard.cc
  io/opencv_storage_tree.cc
  io/text_reader.cc
  metrics/latency.cc
  occupancy/mask_exr.cc
  occupancy/occupancy_map.cc
  parts/part_observation.cc
  render/label_renderer.cc
  skeleton/detections.cc
  skeleton/layout.cc)
target_include_directories(tcap_common PUBLIC ${CMAKE_SOURCE_DIR})
target_include_directories(tcap_common SYSTEM PRIVATE ${TOMLPLUSPLUS_INCLUDE_DIR})
target_link_libraries(tcap_common
  PUBLIC Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json opencv_core opencv_imgproc opencv_calib3d fmt::fmt ZLIB::ZLIB pugixml::static
          OpenEXR::OpenEXR yaml-cpp)

add_subdirectory(dds)
add_subdirectory(recording)

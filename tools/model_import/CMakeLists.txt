# tools/model_import: the model importer (TF.js graph model -> ONNX for OpenCV DNN) and its
# recipes (target tcap_model_import), used by `tcap models import` and its tests only; the
# nodes read the ONNX files it writes. Its own library so that nothing else pulls in the
# ONNX protobuf schemas.
find_package(ONNX REQUIRED)
find_package(Protobuf REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core dnn)
add_library(tcap_model_import
  constant_folding.cc
  model_import.cc
  model_recipe.cc
  nn_ops.cc
  onnx_graph_builder.cc
  op_rules.cc
  sha256.cc
  static_info.cc
  tensor.cc
  tensor_ops.cc
  tf_padding.cc
  tfjs_graph_model.cc
  tfjs_to_onnx.cc
  tfjs_weights.cc)
target_include_directories(tcap_model_import PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(tcap_model_import
  PUBLIC tcap_common nlohmann_json::nlohmann_json opencv_core opencv_dnn
  PRIVATE onnx_proto protobuf::libprotobuf)

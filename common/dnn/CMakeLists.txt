# common/dnn: the model importer (TF.js graph model -> ONNX for OpenCV DNN) and its recipes
# (target tcap_dnn). Separate from tcap_common so that the algorithms never pull in
# protobuf or OpenCV DNN.
find_package(ONNX REQUIRED)
find_package(Protobuf REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core dnn)
file(GLOB TCAP_DNN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(tcap_dnn ${TCAP_DNN_SOURCES})
target_include_directories(tcap_dnn PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(tcap_dnn
  PUBLIC tcap_common nlohmann_json::nlohmann_json opencv_core opencv_dnn
  PRIVATE onnx_proto protobuf::libprotobuf)
target_compile_definitions(tcap_dnn PRIVATE TCAP_VERSION_STRING="${PROJECT_VERSION}")

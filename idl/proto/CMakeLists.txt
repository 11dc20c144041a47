# idl/proto: protobuf schemas of the files tcap writes (recordings) -> target tcap_idl_proto.
find_package(Protobuf REQUIRED)

add_library(tcap_idl_proto STATIC)
# protoc names its output after the proto's path below this folder (just "recording.pb.h"),
# so it writes into <build>/generated/idl/proto/ and <build>/generated is the include root:
# code includes "idl/proto/recording.pb.h", mirroring the schema's place in the source tree.
set(TCAP_PROTO_ROOT ${CMAKE_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${TCAP_PROTO_ROOT}/idl/proto)
protobuf_generate(
  TARGET tcap_idl_proto
  LANGUAGE cpp
  PROTOS ${CMAKE_CURRENT_SOURCE_DIR}/recording.proto
  PROTOC_OUT_DIR ${TCAP_PROTO_ROOT}/idl/proto)
target_include_directories(tcap_idl_proto PUBLIC ${TCAP_PROTO_ROOT})
target_link_libraries(tcap_idl_proto PUBLIC protobuf::libprotobuf)
# protoc's output is not ours to keep warning-free under -Wpedantic.
target_compile_options(tcap_idl_proto PRIVATE -w)
set_target_properties(tcap_idl_proto PROPERTIES POSITION_INDEPENDENT_CODE ON)

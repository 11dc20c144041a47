# common/recording: the recording file (idl/proto/recording.proto) writer and reader.
# Separate from tcap_common so that the algorithms never pull in protobuf.
add_library(tcap_recording
  index_spill.cc
  record_file.cc
  recording_format.cc
  recording_reader.cc
  recording_writer.cc)
target_include_directories(tcap_recording PUBLIC ${CMAKE_SOURCE_DIR})
# PUBLIC: recording_format.h exposes the generated message types.
target_link_libraries(tcap_recording PUBLIC tcap_common tcap_idl_proto PRIVATE fmt::fmt)
# The header records which tcap wrote a file.
target_compile_definitions(tcap_recording PRIVATE TCAP_VERSION_STRING="${PROJECT_VERSION}")

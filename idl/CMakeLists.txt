# idl/: wire and file schemas.
#   idl/dds/    Cyclone DDS IDL types, compiled by idlc  -> target tcap_idl_dds
#   idl/proto/  protobuf schemas of recordings, by protoc -> target tcap_idl_proto
foreach(part dds proto)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

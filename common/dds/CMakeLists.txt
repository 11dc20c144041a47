# common/dds: the C++ RAII layer over Cyclone DDS's C API (target tcap_dds). Only node code
# links it; the algorithms stay transport-free (DESIGN.md section 3). mask_message.cc
# turns occupancy maps (common/occupancy) into the wire's visibility masks and back.

if(NOT TARGET CycloneDDS::ddsc)  # normally made global by idl/dds, configured first
  find_package(CycloneDDS REQUIRED)
endif()

# DDS Security: libcrypto checks the signed documents; Cyclone's plugins are loaded by full
# path (Debian installs them off the library path).
find_package(OpenSSL REQUIRED)
find_library(TCAP_DDS_SECURITY_AUTH_LIB dds_security_auth
  PATHS /usr/lib/x86_64-linux-gnu/libddsc0debian /usr/lib/aarch64-linux-gnu/libddsc0debian)
if(NOT TCAP_DDS_SECURITY_AUTH_LIB)
  message(FATAL_ERROR "Cyclone DDS's security plugins (libdds_security_auth.so) not found: install libddsc0debian")
endif()
get_filename_component(TCAP_DDS_SECURITY_PLUGIN_DIR ${TCAP_DDS_SECURITY_AUTH_LIB} DIRECTORY)

# Embed the shipped XML configs in the library, so a node needs no file at run time and the
# files in config/ stay the single source of truth.
set(config_dir ${CMAKE_CURRENT_SOURCE_DIR}/config)
file(READ ${config_dir}/loopback.xml TCAP_DDS_LOOPBACK_XML)
file(READ ${config_dir}/lan-unicast.xml TCAP_DDS_LAN_UNICAST_XML)
foreach(xml TCAP_DDS_LOOPBACK_XML TCAP_DDS_LAN_UNICAST_XML)
  if(${xml} MATCHES "\\)tcap_xml\"")
    message(FATAL_ERROR "${xml}: the XML must not contain the raw-string terminator )tcap_xml\"")
  endif()
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${config_dir}/loopback.xml ${config_dir}/lan-unicast.xml)
configure_file(config_files.cc.in ${CMAKE_CURRENT_BINARY_DIR}/config_files.cc @ONLY)

add_library(tcap_dds
  config.cc
  convert.cc
  convert_parts.cc
  convert_masks.cc
  error.cc
  mask_message.cc
  participant.cc
  qos.cc
  security.cc
  topic.cc
  topics.cc
  waitset.cc
  ${CMAKE_CURRENT_BINARY_DIR}/config_files.cc)
target_include_directories(tcap_dds PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(tcap_dds PUBLIC tcap_common tcap_idl_dds CycloneDDS::ddsc OpenSSL::Crypto)
# The shipped files, for tools that take a path (CYCLONEDDS_URI=file://..., ddsperf).
target_compile_definitions(tcap_dds PUBLIC TCAP_DDS_CONFIG_DIR="${config_dir}"
  PRIVATE TCAP_DDS_SECURITY_PLUGIN_DIR="${TCAP_DDS_SECURITY_PLUGIN_DIR}")

# idl/dds: the DDS wire types (tcap.idl), compiled to C by Cyclone DDS's idlc at build time.
#
# Target tcap_idl_dds: a static library holding the generated tcap.c (the topic descriptors
# tcap_*_desc) with the generated tcap.h on its PUBLIC include path (#include "tcap.h").
#
# Why not use the target idlc_generate() makes directly: Cyclone's idlc_generate creates an
# INTERFACE library whose generated .c is an INTERFACE source, so every target linking it
# compiles its own copy of the descriptors (duplicate symbols once two libraries link it).
# Building the generated code once, here, avoids that.

find_package(CycloneDDS REQUIRED)
# Debian's CycloneDDS config creates directory-scoped imported targets; promote them all so
# that common/dds and the tests (other directories) see the same CycloneDDS::ddsc, and a
# later find_package(CycloneDDS) elsewhere finds the complete set and returns early (its
# targets file aborts when only some of them are visible).
foreach(tgt CycloneDDS::ddsc CycloneDDS::idl CycloneDDS::dds_security_ac CycloneDDS::dds_security_auth
            CycloneDDS::dds_security_crypto)
  get_target_property(is_global ${tgt} IMPORTED_GLOBAL)
  if(NOT is_global)
    set_target_properties(${tgt} PROPERTIES IMPORTED_GLOBAL TRUE)
  endif()
endforeach()

# Nested types default to final (compact encoding); the IDL marks topic types @appendable.
# Without an explicit default idlc warns that the default may change in a later release.
idlc_generate(TARGET tcap_idl_dds_generated
  FILES ${CMAKE_CURRENT_SOURCE_DIR}/tcap.idl
  DEFAULT_EXTENSIBILITY final)

add_library(tcap_idl_dds STATIC ${CMAKE_CURRENT_BINARY_DIR}/tcap.c)
add_dependencies(tcap_idl_dds tcap_idl_dds_generated_generate)
target_include_directories(tcap_idl_dds PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(tcap_idl_dds PUBLIC CycloneDDS::ddsc)
set_target_properties(tcap_idl_dds PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The generated C uses designated initialisers and casts that -Wpedantic flags; it is not ours.
target_compile_options(tcap_idl_dds PRIVATE -w)

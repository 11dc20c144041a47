find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per module folder under tests/, mirroring the source tree.
function(tcap_module_tests module)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cc)
  if(NOT sources)
    return()
  endif()
  add_executable(tcap_${module}_tests ${sources})
  target_link_libraries(tcap_${module}_tests PRIVATE ${ARGN} GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(tcap_${module}_tests PRIVATE
    TCAP_SHARED_DIR="${TCAP_SHARED_DIR}" TCAP_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  gtest_discover_tests(tcap_${module}_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

tcap_module_tests(common tcap_common)
tcap_module_tests(edge tcap_edge)
tcap_module_tests(fusion tcap_fusion)
tcap_module_tests(orchestration tcap_orchestration)

# orchestration/: the tcap command-line tool and the node executables. Commands live in
# the library; the mains are thin.
file(GLOB TCAP_ORCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER TCAP_ORCH_SOURCES EXCLUDE REGEX ".*main\\.cc$")
add_library(tcap_orchestration ${TCAP_ORCH_SOURCES})
target_include_directories(tcap_orchestration PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(tcap_orchestration PUBLIC tcap_fusion_node tcap_edge_node tcap_recording tcap_fusion tcap_edge tcap_dnn tcap_common
  PRIVATE CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json yaml-cpp)

add_executable(tcap main.cc)
target_link_libraries(tcap PRIVATE tcap_orchestration CLI11::CLI11)
add_executable(tcap-edge edge_main.cc)
target_link_libraries(tcap-edge PRIVATE tcap_orchestration CLI11::CLI11)
add_executable(tcap-fusion fusion_main.cc)
target_link_libraries(tcap-fusion PRIVATE tcap_orchestration CLI11::CLI11)

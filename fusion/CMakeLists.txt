# fusion/: 4D association, tracking and (later) fitting. Plain algorithms: no DDS here.
file(GLOB_RECURSE TCAP_FUSION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(tcap_fusion ${TCAP_FUSION_SOURCES})
target_include_directories(tcap_fusion PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(tcap_fusion PUBLIC tcap_common)

# common/: geometry, skeleton layouts, dataset I/O, synthetic world, metrics (tcap_common);
# the DDS layer (common/dds -> tcap_dds) and recordings (common/recording -> tcap_recording)
# are separate libraries so that the algorithms never link a transport.
file(GLOB_RECURSE TCAP_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER TCAP_COMMON_SOURCES EXCLUDE REGEX ".*/common/(dds|recording|dnn)/.*")
find_package(ZLIB REQUIRED)
# Calibration files: pugixml (Qualisys XML) is linked statically and toml++ is used
# header-only (io/calibration_toml.cc), so the binaries need neither at run time.
find_package(pugixml REQUIRED)
find_path(TOMLPLUSPLUS_INCLUDE_DIR toml++/toml.h REQUIRED)
add_library(tcap_common ${TCAP_COMMON_SOURCES})
target_include_directories(tcap_common PUBLIC ${CMAKE_SOURCE_DIR})
target_include_directories(tcap_common SYSTEM PRIVATE ${TOMLPLUSPLUS_INCLUDE_DIR})
target_link_libraries(tcap_common
  PUBLIC Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json opencv_core opencv_imgproc opencv_calib3d fmt::fmt ZLIB::ZLIB pugixml::static)

foreach(part dds recording dnn)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

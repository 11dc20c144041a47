find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per library, over the test folders that mirror its source folders
# (tests/<library folder>/<concept>/<file>_test.cc); tests/support holds shared fixtures,
# tests/integration the end-to-end regression over the shared data.
#   tcap_tests(NAME FOLDERS <folders under tests/> LIBS <libraries>)
function(tcap_tests name)
  cmake_parse_arguments(T "" "" "FOLDERS;LIBS" ${ARGN})
  set(sources)
  foreach(folder ${T_FOLDERS})
    file(GLOB found CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cc)
    if(NOT found)
      message(FATAL_ERROR "tests/${folder}: no *_test.cc (a test folder per source folder)")
    endif()
    list(APPEND sources ${found})
  endforeach()
  add_executable(tcap_${name}_tests ${sources})
  target_link_libraries(tcap_${name}_tests PRIVATE ${T_LIBS} GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(tcap_${name}_tests PRIVATE
    TCAP_SHARED_DIR="${TCAP_SHARED_DIR}" TCAP_BIN_DIR="${CMAKE_BINARY_DIR}/bin" TCAP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(tcap_${name}_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

tcap_tests(common
  FOLDERS common/body_model common/geometry common/io common/metrics common/occupancy common/parts common/render
          common/skeleton
  LIBS tcap_common)
tcap_tests(dds FOLDERS common/dds LIBS tcap_dds)
tcap_tests(recording FOLDERS common/recording LIBS tcap_recording)
tcap_tests(edge FOLDERS edge/bootstrap edge/camera edge/capture edge/detectors LIBS tcap_edge tcap_synthetic)
tcap_tests(edge_node FOLDERS edge/node LIBS tcap_edge_node tcap_synthetic)
tcap_tests(fusion
  FOLDERS fusion/assembly fusion/association fusion/feedback fusion/fitting fusion/output fusion/pipeline
          fusion/quality fusion/tracking
  LIBS tcap_fusion tcap_synthetic tcap_eval)
# The viewer's server tests talk to it with civetweb's own HTTP and WebSocket clients.
find_package(civetweb CONFIG REQUIRED)
tcap_tests(viewer FOLDERS fusion/viewer LIBS tcap_viewer civetweb::civetweb)
tcap_tests(export FOLDERS fusion/export LIBS tcap_export tcap_synthetic TinyGLTF::TinyGLTF PkgConfig::LIBLO)
# Its own binary: the health exporter's civetweb threads must not share a process with
# OpenCV videoio's libraries.
tcap_tests(fusion_node FOLDERS fusion/node LIBS tcap_fusion_node tcap_synthetic)
tcap_tests(calibration FOLDERS calibration/board calibration/check calibration/extrinsics calibration/intrinsics
          calibration/sync
  LIBS tcap_calibration tcap_synthetic opencv_imgcodecs opencv_imgproc opencv_calib3d)
tcap_tests(synthetic FOLDERS synthetic LIBS tcap_synthetic)
tcap_tests(eval FOLDERS eval LIBS tcap_eval)
tcap_tests(model_import FOLDERS tools/model_import LIBS tcap_model_import)
tcap_tests(orchestration
  FOLDERS orchestration/bench orchestration/cli orchestration/cluster orchestration/nodes orchestration/process
          orchestration/security orchestration/sim
  LIBS tcap_orchestration PkgConfig::LIBLO)
tcap_tests(integration FOLDERS integration LIBS tcap_orchestration)

# The product nodes link no synthetic or evaluation code: no symbol the binaries define
# comes from those libraries.
add_test(NAME ProductNodes.LinkNoSyntheticOrEvaluationCode
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/orchestration/nodes/product_link_test.sh
          $<TARGET_FILE:tcap-edge> $<TARGET_FILE:tcap-fusion> -- $<TARGET_FILE:tcap_synthetic> $<TARGET_FILE:tcap_eval>
          $<TARGET_FILE:tcap_sim_nodes>)

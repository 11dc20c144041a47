# tests/fuzz: libFuzzer harnesses for every parser of outside bytes (issue 18), built only
# with -DTCAP_FUZZ=ON and clang (scripts/fuzz.sh configures build-fuzz that way); the
# normal build never sees them. Each harness is one tcap_fuzzer line:
#   tcap_fuzzer(NAME LIBS <libraries> [SOURCES <extra .cc files of the code under test>])
# builds fuzz_NAME from NAME_fuzz.cc; scripts/fuzz.sh seeds its corpus from seeds/NAME/ and
# runs every fuzz_* it finds. Target tcap_fuzzers builds them all.
add_custom_target(tcap_fuzzers)
# toml++'s internal assertions are off, as in the release build: a malformed table name
# trips one (parse_key) that release builds skip to report the syntax error
# (tests/common/io/fuzz_regressions_test.cc checks that IoError).
set_source_files_properties(${CMAKE_SOURCE_DIR}/common/io/calibration_toml.cc DIRECTORY ${CMAKE_SOURCE_DIR}/common
  PROPERTIES COMPILE_OPTIONS "-DTOML_ASSERT(expr)=static_cast<void>(0)")
function(tcap_fuzzer name)
  cmake_parse_arguments(F "" "" "LIBS;SOURCES" ${ARGN})
  add_executable(fuzz_${name} ${name}_fuzz.cc ${F_SOURCES})
  target_link_libraries(fuzz_${name} PRIVATE ${F_LIBS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(tcap_fuzzers fuzz_${name})
endfunction()

tcap_fuzzer(calibration_json LIBS tcap_common)
tcap_fuzzer(calibration_yaml LIBS tcap_common)
tcap_fuzzer(calibration_xml LIBS tcap_common)
tcap_fuzzer(calibration_toml LIBS tcap_common)
tcap_fuzzer(calibration_qualisys LIBS tcap_common)
tcap_fuzzer(detections_4da LIBS tcap_common)
tcap_fuzzer(openpose_json LIBS tcap_common)
tcap_fuzzer(keypoints3d_json LIBS tcap_common)
tcap_fuzzer(npz LIBS tcap_common)
tcap_fuzzer(shelf_gt LIBS tcap_common SOURCES ${CMAKE_SOURCE_DIR}/eval/shelf_gt_io.cc)
tcap_fuzzer(recording LIBS tcap_recording)
# The TF.js reader's own files, not all of tcap_model_import (the ONNX side is no parser of
# outside bytes, and the fuzz build stays short).
set(model_import ${CMAKE_SOURCE_DIR}/tools/model_import)
tcap_fuzzer(tfjs_model LIBS tcap_common nlohmann_json::nlohmann_json opencv_core
  SOURCES ${model_import}/tfjs_graph_model.cc ${model_import}/tfjs_weights.cc ${model_import}/tensor.cc)
tcap_fuzzer(mask_rle LIBS tcap_dds)
# DDS sample validation (issue 18): a BodyDetections sample off the wire, then frame assembly.
tcap_fuzzer(dds_detections LIBS tcap_dds
  SOURCES ${CMAKE_SOURCE_DIR}/fusion/assembly/frame_assembler.cc ${CMAKE_SOURCE_DIR}/fusion/assembly/frame_id_guard.cc)
# Every topic a node reads, from serialized bytes: Cyclone's CDR validation, then FromWire.
tcap_fuzzer(dds_samples LIBS tcap_dds)
# The cluster config (orchestration/cluster): YAML, ids, hosts, sources, synthetic rigs.
tcap_fuzzer(cluster_yaml LIBS tcap_synthetic tcap_export yaml-cpp
  SOURCES ${CMAKE_SOURCE_DIR}/orchestration/cluster/cluster_config.cc)

// The inputs the libFuzzer harnesses (tests/fuzz) found crashing a common/io reader, each
// now an IoError naming the file: one test per finding, named after its harness.
#include <string>

#include "common/io/calibration_io.h"
#include "tests/support/io_test_util.h"

namespace tcap {
namespace {

using testing_io::ScratchDir;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

// fuzz_calibration_yaml: a top level that is no map made OpenCV's FileNode::operator[]
// assert (cv::Exception escaped the reader). The reader now refuses it by name.
TEST(FuzzRegressionsTest, CalibrationYamlTopLevelThatIsNoMap) {
  ScratchDir dir;
  for (const std::string text : {"%YAML:1.0 `%YAML:1-.0\n----\n", "%YAML:1.0\n---\n- 1\n- 2\n", "%YAML:1.0\n---\n7\n"}) {
    SCOPED_TRACE(text);
    EXPECT_IO_ERROR(LoadCalibration(dir.Write("c.yml", text)), AllOf(HasSubstr("c.yml"), HasSubstr("top level is not a map")));
  }
}

// fuzz_calibration_toml: a control character opening a table name ("[\x1d...") trips an
// internal assertion of toml++ 3.3 (parse_key) in a build with assertions; without them
// (tcap's builds) the parser reports the bad key.
TEST(FuzzRegressionsTest, CalibrationTomlControlCharacterInTableName) {
  ScratchDir dir;
  EXPECT_IO_ERROR(LoadCalibration(dir.Write("c.toml", "[\x1d" "am_01]\nname = \"cam_01\"\n")),
                  AllOf(HasSubstr("c.toml:1"), HasSubstr("not valid TOML")));
}

// fuzz_calibration_toml: a non-ASCII character where whitespace may stand ("\xc2\xa1",
// U+00A1) made toml++ 3.3 reach __builtin_unreachable (UBSan: "execution reached an
// unreachable program point"). Refused before toml++ sees it; in strings and comments it
// stays valid.
TEST(FuzzRegressionsTest, CalibrationTomlNonAsciiOutsideStrings) {
  ScratchDir dir;
  EXPECT_IO_ERROR(LoadCalibration(dir.Write("u.toml", "[cam_01]\nname = \"cam_01\"\xc2\xa1\n")),
                  AllOf(HasSubstr("u.toml:2"), HasSubstr("non-ASCII character outside a string")));
  const std::string ok = "# caf\xc3\xa9\n[cam_01]\nname = \"caf\xc3\xa9 \\\" '''\"\nnote = '''\nl\xc3\xa9\n'''\n";
  EXPECT_IO_ERROR(LoadCalibration(dir.Write("ok.toml", ok)), AllOf(HasSubstr("ok.toml"), Not(HasSubstr("non-ASCII"))));
}

// fuzz_calibration_yaml: a corrupt "rows" made OpenCV allocate 16 GiB for one matrix.
TEST(FuzzRegressionsTest, CalibrationYamlMatrixSizeIsBoundedBeforeOpenCvAllocates) {
  ScratchDir dir;
  const std::string yml = "%YAML:1.0\n---\nnames:\n   - \"1\"\nK_1: !!opencv-matrix\n   rows: 400000000\n   cols: 3\n   dt: d\n"
                          "   data: [ 1000., 0., 320., 0., 1000., 240., 0., 0., 1. ]\n";
  EXPECT_IO_ERROR(LoadCalibration(dir.Write("m.yml", yml)),
                  AllOf(HasSubstr("m.yml"), HasSubstr("key \"K_1\": \"rows\" and \"cols\" must be integers in 1..16")));
}

// fuzz_calibration_yaml: a corrupt string node made OpenCV build a std::string of an
// impossible length (std::length_error escaped). The input as found, in tests/common/io/data.
TEST(FuzzRegressionsTest, CalibrationYamlCorruptStringNode) {
  const std::string crash = TCAP_SOURCE_DIR "/tests/common/io/data/fuzz_calibration_yaml_length_error.yml";
  EXPECT_IO_ERROR(LoadCalibration(crash), HasSubstr("fuzz_calibration_yaml_length_error.yml"));
}

// A fuzzed XML calibration with NUL bytes inside its data made OpenCV's FileStorage::open
// read through a null pointer (SEGV; found by a 5 s CI run). Text with a NUL is refused first.
TEST(FuzzRegressionsTest, CalibrationXmlWithNulBytesIsRefusedBeforeOpenCv) {
  ScratchDir dir;
  const std::string crash(
      "<?xml version=\"1.0\"?>\n<opencv_storage>\n<names>\n  \"1\"</names>\n<K_1 type_id=\"opencv-matri"
      "x\">\n  <rows>3</rows>\n  <cols>3</cols>\n  <dt>d</dt>\n  <data>\n    1000. 0. 320. 0. 1000.<?xm"
      "l version=\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00"""
      "\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00"""
      "\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00"""
      "\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00"""
      "\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\x00""\"1.0"
      "\"?>\xff""\xff""~\xff""\xd8"".\xb4""\xb4""_storage>\n<names>\n  \"1\"</names>\n<K_1 type_id=\"op"
      "encv 2-mat",
      337);
  EXPECT_IO_ERROR(LoadCalibration(dir.Write("c.xml", crash)), AllOf(HasSubstr("c.xml"), HasSubstr("NUL character")));
}

// A 68-byte fuzzed YAML calibration with a NUL in its first line kept OpenCV's
// FileStorage::open busy for more than 12 s (the same bytes without the NUL fail at once):
// the NUL refusal answers it before OpenCV sees it.
TEST(FuzzRegressionsTest, CalibrationYamlThatHungOpenCvIsRefusedForItsNulByte) {
  ScratchDir dir;
  const std::string hang(
      "%YAML:1.0\x99""\xf9""\x00""--\nnames:\n   - \"1\"\n\"1\"\n   - \"2\"\nK \xdb"". ]_!_1: !ecmv\x90""po:-at", 68);
  EXPECT_IO_ERROR(LoadCalibration(dir.Write("c.yml", hang)), AllOf(HasSubstr("c.yml"), HasSubstr("byte 11 is a NUL character")));
}

// A 16-byte fuzzed XML calibration, a declaration cut off after an attribute name, made
// OpenCV's FileStorage::open read through a bad pointer (SEGV; a 10-minute fuzz run):
// malformed markup is refused before OpenCV sees it.
TEST(FuzzRegressionsTest, CalibrationXmlWithAnUnclosedDeclarationIsRefusedBeforeOpenCv) {
  ScratchDir dir;
  EXPECT_IO_ERROR(LoadCalibration(dir.Write("c.xml", "<?xml versionp= ")),
                  AllOf(HasSubstr("c.xml:1"), HasSubstr("not well-formed XML")));
}

// YAML calibrations that kept OpenCV 4.6's FileStorage::open looping at 100 % CPU (found by
// fuzzing, minimized): "---" glued to text, a key on the "%YAML:1.0" line followed by an
// indented key, text after a "..." document end. Each guard against one trigger was followed
// by another, so OpenCV no longer parses YAML; yaml-cpp reads these in microseconds and the
// reader names what is missing.
TEST(FuzzRegressionsTest, CalibrationYamlThatHungOpenCvIsReadWithoutOpenCv) {
  ScratchDir dir;
  for (const std::string text : {"%YAML:1.\n---L:0\n-  -\n", "%YAML:1.0 a: 3\n   b: d\n.0\n-\n",
                                 "%YAML:1.0\n---\na:\n   - \"0\"\n... -x\n"}) {
    SCOPED_TRACE(text);
    EXPECT_IO_ERROR(LoadCalibration(dir.Write("c.yml", text)), HasSubstr("c.yml"));
  }
}

// Two fuzzed calibrations of 2 and 6 bytes (" ," and ",0[\xb7[p") made the YAML check's
// yaml-cpp LoadAll create nodes until memory ran out; the check loads one document.
TEST(FuzzRegressionsTest, TinyCalibrationsThatExhaustedYamlCppAreRefused) {
  ScratchDir dir;
  EXPECT_IO_ERROR(LoadCalibration(dir.Write("c.xml", " ,")), HasSubstr("c.xml"));
  EXPECT_IO_ERROR(LoadCalibration(dir.Write("c.yml", ",0[\xb7[p")), HasSubstr("c.yml"));
}

}  // namespace
}  // namespace tcap

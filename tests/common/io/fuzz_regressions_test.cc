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

// fuzz_calibration_yaml: a top level that is no map made OpenCV's FileNode::operator[]
// assert (cv::Exception escaped the reader).
TEST(FuzzRegressionsTest, CalibrationYamlTopLevelThatIsNoMap) {
  ScratchDir dir;
  const std::string crash = "%YAML:1.0 `%YAML:1-.0\n----\n";
  EXPECT_IO_ERROR(LoadCalibration(dir.Write("c.yml", crash)), AllOf(HasSubstr("c.yml"), HasSubstr("OpenCV FileStorage")));
}

// fuzz_calibration_toml: a control character opening a table name ("[\x1d...") trips an
// internal assertion of toml++ 3.3 (parse_key) in a build with assertions; without them
// (tcap's builds) the parser reports the bad key.
TEST(FuzzRegressionsTest, CalibrationTomlControlCharacterInTableName) {
  ScratchDir dir;
  EXPECT_IO_ERROR(LoadCalibration(dir.Write("c.toml", "[\x1d" "am_01]\nname = \"cam_01\"\n")),
                  AllOf(HasSubstr("c.toml:1"), HasSubstr("not valid TOML")));
}

}  // namespace
}  // namespace tcap

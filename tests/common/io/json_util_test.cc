#include "common/io/json_util.h"

#include "common/io/calibration_io.h"
#include "common/io/keypoints3d_io.h"
#include "tests/support/io_test_util.h"

namespace tcap {
namespace {

using testing_io::ScratchDir;
using ::testing::AllOf;
using ::testing::HasSubstr;

std::string Nested(int depth) { return std::string(depth, '[') + std::string(depth, ']'); }

// Issue 18: `{"0":` + [ x 100000 + ] x 100000 + `}` overflowed the stack (the error preview
// serialised the whole nested value).
TEST(JsonUtilTest, DeepNestingIsRefusedNamingTheFile) {
  ScratchDir dir;
  const std::string deep = "{\"0\":" + Nested(100000) + "}";
  EXPECT_IO_ERROR(LoadCalibration(dir.Write("calib.json", deep)), AllOf(HasSubstr("calib.json"), HasSubstr("deeper than 64")));
  EXPECT_IO_ERROR(ReadKeypoints3D(dir.Write("000000.json", Nested(100000))), AllOf(HasSubstr("000000.json"), HasSubstr("deeper")));
  EXPECT_NO_THROW(detail::ParseJson(Nested(detail::kMaxJsonDepth), "x"));
  EXPECT_IO_ERROR(detail::ParseJson(Nested(detail::kMaxJsonDepth + 1), "x"), HasSubstr("deeper than 64"));
}

TEST(JsonUtilTest, RepeatedKeysAreRefusedAtAnyDepth) {
  EXPECT_NO_THROW(detail::ParseJson(R"({"a": {"b": 1}, "b": {"b": 2}})", "x"));
  EXPECT_IO_ERROR(detail::ParseJson(R"({"a": [{"k": 1, "k": 2}]})", "in.json"),
                  AllOf(HasSubstr("in.json"), HasSubstr("key \"k\" appears twice")));
}

// Issue 18: `eval --gt /dev/zero` read 1 GB; a folder given as a file aborted.
TEST(JsonUtilTest, NonRegularFilesAreRefusedBeforeReading) {
  ScratchDir dir;
  EXPECT_IO_ERROR(detail::LoadJsonFile("/dev/zero"), AllOf(HasSubstr("/dev/zero"), HasSubstr("not a regular file")));
  std::filesystem::create_directories(dir.Path("folder.json"));
  EXPECT_IO_ERROR(ReadKeypoints3D(dir.Path("folder.json")), AllOf(HasSubstr("folder.json"), HasSubstr("is a folder")));
  EXPECT_IO_ERROR(detail::LoadJsonFile(dir.Write("big.json", std::string(2000, ' ') + "1"), 1000),
                  AllOf(HasSubstr("big.json"), HasSubstr("2001 bytes")));
  EXPECT_IO_ERROR(detail::LoadJsonFile(dir.Path("missing.json")), HasSubstr("cannot open"));
}

}  // namespace
}  // namespace tcap

#include "common/io/keypoints3d_io.h"

#include "tests/support/io_test_util.h"

namespace tcap {
namespace {

using testing_io::ReadText;
using testing_io::ReplaceOnce;
using testing_io::ScratchDir;
using ::testing::AllOf;
using ::testing::HasSubstr;

std::vector<Skeleton3D> Sample() {
  std::vector<Skeleton3D> s(2);
  s[0].id = 3;
  s[0].joints = Eigen::Matrix4Xd::Random(4, 19);
  s[0].joints.row(3).setConstant(0.9);
  s[1].id = 0;
  s[1].joints = Eigen::Matrix4Xd::Random(4, 19) * 2.0;
  s[1].joints(3, 4) = 0.0;  // a joint that was not estimated
  return s;
}

TEST(IoKeypoints3DTest, RoundTrip) {
  ScratchDir dir;
  const std::vector<Skeleton3D> in = Sample();
  const std::string path = dir.Path("out/keypoints3d/" + Keypoints3DFileName(0));  // parent dirs are created
  WriteKeypoints3D(path, in);
  const std::vector<Skeleton3D> out = ReadKeypoints3D(path);
  ASSERT_EQ(out.size(), in.size());
  for (size_t p = 0; p < in.size(); ++p) {
    EXPECT_EQ(out[p].id, in[p].id);
    ASSERT_EQ(out[p].joints.cols(), 19);
    EXPECT_LT((out[p].joints - in[p].joints).cwiseAbs().maxCoeff(), 1e-6);
  }
  EXPECT_THAT(ReadText(path), HasSubstr("\"keypoints3d\""));
  WriteKeypoints3D(dir.Path("empty.json"), {});
  EXPECT_TRUE(ReadKeypoints3D(dir.Path("empty.json")).empty());
}

TEST(IoKeypoints3DTest, FileNamesAndFolder) {
  EXPECT_EQ(Keypoints3DFileName(0), "000000.json");
  EXPECT_EQ(Keypoints3DFileName(42), "000042.json");
  EXPECT_EQ(Keypoints3DFileName(1234567), "1234567.json");
  EXPECT_THROW(Keypoints3DFileName(-1), IoError);
  ScratchDir dir;
  for (int f = 0; f < 3; ++f) {
    std::vector<Skeleton3D> people(f, Sample()[0]);
    for (int p = 0; p < f; ++p) people[p].id = p;
    WriteKeypoints3D(dir.Path(Keypoints3DFileName(f)), people);
  }
  WriteKeypoints3D(dir.Path(Keypoints3DFileName(4)), {});  // after a gap: not read with -1
  const auto all = ReadKeypoints3DFolder(dir.Path(""));
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[2].size(), 2u);
  EXPECT_EQ(ReadKeypoints3DFolder(dir.Path(""), 2).size(), 2u);
  EXPECT_IO_ERROR(ReadKeypoints3DFolder(dir.Path(""), 4), AllOf(HasSubstr("000003.json"), HasSubstr("not found")));
  EXPECT_IO_ERROR(ReadKeypoints3DFolder(dir.Path("nope")), HasSubstr("nope"));
}

TEST(IoKeypoints3DTest, ErrorsNameFileAndField) {
  ScratchDir dir;
  const std::string good = R"([{"id": 1, "keypoints3d": [[0.1, 0.2, 0.3, 1.0], [0.4, 0.5, 0.6, 0.9]]}])";
  auto load = [&](const std::string& name, const std::string& text) { return ReadKeypoints3D(dir.Write(name, text)); };
  ASSERT_EQ(load("ok.json", good).size(), 1u);
  EXPECT_IO_ERROR(load("trunc.json", good.substr(0, 30)), AllOf(HasSubstr("trunc.json"), HasSubstr("invalid JSON")));
  EXPECT_IO_ERROR(load("count.json", ReplaceOnce(good, "0.6, 0.9]", "0.6, 0.9, 7]")),
                  AllOf(HasSubstr("count.json: [0].keypoints3d[1]"), HasSubstr("expected 4 or 3 numbers"), HasSubstr("found 5")));
  EXPECT_IO_ERROR(load("mixed.json", ReplaceOnce(good, "0.6, 0.9]", "0.6]")),
                  AllOf(HasSubstr("mixed.json: [0].keypoints3d[1]"), HasSubstr("expected 4 values")));
  EXPECT_IO_ERROR(load("nan.json", ReplaceOnce(good, "0.5", "NaN")), AllOf(HasSubstr("nan.json"), HasSubstr("invalid JSON")));
  EXPECT_IO_ERROR(load("nanstr.json", ReplaceOnce(good, "0.5", "\"nan\"")),
                  AllOf(HasSubstr("nanstr.json: [0].keypoints3d[1][1]"), HasSubstr("expected a number")));
  EXPECT_IO_ERROR(load("range.json", ReplaceOnce(good, "\"id\": 1", "\"id\": -7")), AllOf(HasSubstr("range.json: [0].id"), HasSubstr("out of range")));
  EXPECT_IO_ERROR(load("noid.json", ReplaceOnce(good, "\"id\"", "\"ID\"")), HasSubstr("noid.json: [0]: missing field \"id\""));
  EXPECT_IO_ERROR(load("nokp.json", ReplaceOnce(good, "\"keypoints3d\"", "\"kp\"")), HasSubstr("nokp.json: [0]: missing field \"keypoints3d\""));
  EXPECT_IO_ERROR(load("dup.json", "[" + good.substr(1, good.size() - 2) + "," + good.substr(1)),
                  AllOf(HasSubstr("dup.json: [1].id"), HasSubstr("twice")));
  std::vector<Skeleton3D> s = Sample();
  s[1].joints(2, 7) = std::nan("");
  EXPECT_IO_ERROR(WriteKeypoints3D(dir.Path("w.json"), s), AllOf(HasSubstr("w.json"), HasSubstr("id 0"), HasSubstr("joint 7")));
}

}  // namespace
}  // namespace tcap

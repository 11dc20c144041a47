#include "orchestration/cli/eval_shelf.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unistd.h>

#include "common/io/keypoints3d_io.h"
#include "tests/eval/shelf_test_util.h"

namespace tcap {
namespace {

namespace fs = std::filesystem;

// A scratch folder with a GT file of `frames` frames (actors 0 and 2 in every frame) and
// predictions copied from it for frames [pred_first, pred_last] under keypoints3d/.
class EvalShelfFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tcap_eval_shelf_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  void Write(int frames, int pred_first, int pred_last) {
    std::ofstream gt(gt_path());
    gt << "15 " << frames << "\n";
    for (int f = 0; f < frames; ++f) {
      const ShelfPerson people[2] = {testing::MakeStandingGt(0, 0.1 * f, 0.0), testing::MakeStandingGt(2, 0.1 * f, 2.0)};
      gt << "2\n";
      for (const ShelfPerson& p : people) {
        gt << p.id << "\n";
        for (int r = 0; r < 4; ++r) {
          for (int j = 0; j < 15; ++j) gt << (r < 3 ? p.joints(r, j) : 1.0) << (j < 14 ? " " : "\n");
        }
      }
      if (f >= pred_first && f <= pred_last)
        WriteKeypoints3D((dir_ / "keypoints3d" / Keypoints3DFileName(f)).string(),
                         {testing::MakeBody25FromGt(people[1], 7), testing::MakeBody25FromGt(people[0], 3)});
    }
  }
  std::string gt_path() const { return (dir_ / "gt.txt").string(); }

  int Run(EvalShelfArgs args) {
    out_.str(""), err_.str("");
    if (args.gt_path.empty()) args.gt_path = gt_path();
    if (args.pred_dir.empty()) args.pred_dir = dir_.string();
    return RunEvalShelf(args, out_, err_);
  }

  fs::path dir_;
  std::ostringstream out_, err_;
};

TEST_F(EvalShelfFixture, ScoresAndWritesJson) {
  Write(5, 0, 4);
  EvalShelfArgs args;
  args.head = HeadModelKind::kReference;
  args.json_out = (dir_ / "report.json").string();
  ASSERT_EQ(Run(args), 0) << err_.str();
  EXPECT_NE(out_.str().find("frames 0-4 (5 scored)"), std::string::npos) << out_.str();
  EXPECT_NE(out_.str().find("A1-A3 mean:  lenient 1.0000"), std::string::npos) << out_.str();
  std::ifstream json_file(args.json_out);
  const nlohmann::json j = nlohmann::json::parse(json_file);
  EXPECT_DOUBLE_EQ(j["pcp"]["lenient"]["a123_mean"].get<double>(), 1.0);
  EXPECT_EQ(j["pcp"]["lenient"]["a123_left_out"], nlohmann::json({1}));
  EXPECT_EQ(j["total_id_switches"].get<int>(), 0);
}

TEST_F(EvalShelfFixture, AcceptsTheKeypointsFolderItselfAndAFrameRange) {
  Write(6, 0, 5);
  EvalShelfArgs args;
  args.pred_dir = (dir_ / "keypoints3d").string();
  args.first_frame = 2;
  args.last_frame = 3;
  ASSERT_EQ(Run(args), 0) << err_.str();
  EXPECT_NE(out_.str().find("frames 2-3 (2 scored)"), std::string::npos) << out_.str();
}

TEST_F(EvalShelfFixture, ShorterPredictionsScoreTheOverlapAndSaySo) {
  Write(6, 0, 3);
  ASSERT_EQ(Run(EvalShelfArgs{}), 0) << err_.str();
  EXPECT_NE(out_.str().find("frames 0-3 (4 scored)"), std::string::npos) << out_.str();
  EXPECT_NE(out_.str().find("overlap"), std::string::npos) << out_.str();
}

TEST_F(EvalShelfFixture, PredictionsOfASubRangeStartLater) {
  Write(6, 2, 5);  // as written by `tcap replay --first-frame 2`
  ASSERT_EQ(Run(EvalShelfArgs{}), 0) << err_.str();
  EXPECT_NE(out_.str().find("frames 2-5 (4 scored)"), std::string::npos) << out_.str();
  EXPECT_NE(out_.str().find("start at frame 2"), std::string::npos) << out_.str();
}

TEST_F(EvalShelfFixture, FitHeadPrintsCoefficients) {
  Write(4, 0, 3);
  EvalShelfArgs args;
  args.fit_head = true;
  args.json_out = (dir_ / "report.json").string();
  ASSERT_EQ(Run(args), 0) << err_.str();
  EXPECT_NE(out_.str().find("Fitted head-frame model (8 matched person-frames)"), std::string::npos) << out_.str();
  std::ifstream json_file(args.json_out);
  EXPECT_EQ(nlohmann::json::parse(json_file)["head_fit"]["samples"].get<int>(), 8);
}

TEST_F(EvalShelfFixture, BadInputsExitWithTwoAndAMessage) {
  Write(3, 0, 2);
  { std::ofstream(gt_path()) << "15 3\n1\n0\n1 2 3\n"; }  // truncated
  EXPECT_EQ(Run(EvalShelfArgs{}), 2);
  EXPECT_NE(err_.str().find("error: "), std::string::npos);
  EXPECT_NE(err_.str().find("gt.txt"), std::string::npos) << err_.str();
  Write(3, 0, 2);
  EvalShelfArgs args;
  args.pred_dir = (dir_ / "missing").string();
  EXPECT_EQ(Run(args), 2);
  EXPECT_NE(err_.str().find("not found"), std::string::npos) << err_.str();
  args = EvalShelfArgs{};
  args.first_frame = 10;
  EXPECT_EQ(Run(args), 2);
  args.first_frame = 2, args.last_frame = 1;
  EXPECT_EQ(Run(args), 2);
  { std::ofstream((dir_ / "keypoints3d" / Keypoints3DFileName(1)).string()) << "{not json"; }
  EXPECT_EQ(Run(EvalShelfArgs{}), 2);
  EXPECT_NE(err_.str().find("000001.json"), std::string::npos) << err_.str();
}

}  // namespace
}  // namespace tcap

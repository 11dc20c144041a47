// The quality report's JSON, printed table, summary line and plots.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "fusion/quality/quality_json.h"
#include "fusion/quality/quality_plots.h"
#include "fusion/quality/quality_table.h"
#include "tests/fusion/quality/quality_test_util.h"

namespace tcap::quality {
namespace {

using testing::ProjectedDetections;
using testing::Rig3;
using testing::StandingPerson;

QualityReport SmallReport(bool parts) {
  QualityInputs in;
  in.cameras = Rig3();
  in.layout = Body25Layout();
  in.fps = 25.0;
  in.parts_recorded = parts;
  for (int f = 0; f < 12; ++f) {
    QualityFrame frame;
    frame.frame_id = 100 + f;
    frame.people = {StandingPerson(2, 0.01 * f * f, 0.0)};
    if (f < 3) frame.people.push_back(StandingPerson(8, 1.5, 0.0));
    frame.views = ProjectedDetections(in.cameras, in.layout, frame.people, {{3, 4}, {3, 4}, {3, 4}});
    in.frames.push_back(frame);
  }
  return ComputeQualityReport(in);
}

TEST(QualityOutput, JsonHoldsTheSummaryAndNullForUnknowns) {
  const nlohmann::json j = nlohmann::json::parse(QualityReportJson(SmallReport(false)));
  EXPECT_EQ(j["layout"], "BODY25");
  EXPECT_EQ(j["frames"]["count"], 12);
  EXPECT_EQ(j["frames"]["first"], 100);
  EXPECT_EQ(j["frames"]["main_id"], 2);
  EXPECT_DOUBLE_EQ(j["summary"]["main_id_fraction"].get<double>(), 1.0);
  EXPECT_NEAR(j["summary"]["reprojection_median_px"].get<double>(), 5.0, 1e-9);
  EXPECT_NEAR(j["summary"]["mean_acceleration"].get<double>(), 0.02 * 25 * 25, 1e-6);
  EXPECT_NEAR(j["summary"]["main_id_median_bone_cv"].get<double>(), 0.0, 1e-9);
  EXPECT_TRUE(j["summary"]["parts"]["left_hand"]["rate"].is_null());
  ASSERT_EQ(j["reprojection"]["cameras"].size(), 3u);
  EXPECT_EQ(j["reprojection"]["cameras"][0]["joints"].size(), 25u);
  EXPECT_EQ(j["reprojection"]["cameras"][0]["joints"][0]["joint"], "Nose");
  ASSERT_EQ(j["people"].size(), 2u);
  EXPECT_EQ(j["people"][1]["id"], 8);
  EXPECT_EQ(j["people"][1]["runs"], nlohmann::json::parse("[[100, 102]]"));
  EXPECT_EQ(j["people"][0]["bones"].size(), 24u);
  EXPECT_TRUE(j["people"][1]["mean_acceleration"].is_number());  // stands still: 0
  EXPECT_EQ(j["options"]["min_track_frames"], 10);
}

TEST(QualityOutput, TableAndSummaryLine) {
  const QualityReport r = SmallReport(true);
  std::ostringstream table;
  PrintQualityTable(r, table);
  EXPECT_NE(table.str().find("Reprojection"), std::string::npos);
  EXPECT_NE(table.str().find("   5.0"), std::string::npos) << table.str();
  const std::string line = QualitySummaryLine(r);
  EXPECT_NE(line.find("2 people (1 with >= 10 frames)"), std::string::npos) << line;
  EXPECT_NE(line.find("main id 2 in 100.0% of 12 frames"), std::string::npos) << line;
  EXPECT_NE(line.find("reprojection median 5.0 px (100% matched), bone CV median 0.0% (0.0% without face bones; main id 0.0%)"),
            std::string::npos) << line;
  EXPECT_NE(line.find("hands L 0% R 0%, face 0%"), std::string::npos) << line;
  EXPECT_NE(QualitySummaryLine(SmallReport(false)).find("no hand/face"), std::string::npos);
}

TEST(QualityOutput, PlotsAreDrawnAndWritten) {
  const QualityReport r = SmallReport(true);
  const std::vector<QualityPlot> plots = DrawQualityPlots(r);
  ASSERT_EQ(plots.size(), 4u);
  for (const QualityPlot& p : plots) {
    EXPECT_GT(p.image.cols, 300) << p.file_name;
    EXPECT_GT(p.image.rows, 80) << p.file_name;
  }
  const std::string dir = (std::filesystem::temp_directory_path() / "tcap_quality_plots_test").string();
  std::filesystem::remove_all(dir);
  const std::vector<std::string> paths = WriteQualityPlots(r, dir);
  ASSERT_EQ(paths.size(), 4u);
  for (const std::string& p : paths) EXPECT_GT(std::filesystem::file_size(p), 1000u) << p;
  std::filesystem::remove_all(dir);
}

TEST(QualityOutput, EmptyRunStillReports) {
  QualityInputs in;
  in.cameras = Rig3();
  in.layout = Body25Layout();
  const QualityReport r = ComputeQualityReport(in);
  EXPECT_NO_THROW(DrawQualityPlots(r));
  const nlohmann::json j = nlohmann::json::parse(QualityReportJson(r));
  EXPECT_TRUE(j["summary"]["reprojection_median_px"].is_null());
  EXPECT_EQ(j["frames"]["main_id"], -1);
}

}  // namespace
}  // namespace tcap::quality

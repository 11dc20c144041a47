// Where a cluster run lost its frames: per edge from the nodes' summaries, and the verdict
// (a run whose edges lost frames to overload is not OK; a restarted edge's rejoin is not overload).
#include "orchestration/cluster/cluster_losses.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace tcap {
namespace {

nlohmann::json Edge(const std::string& name, int restarts, int published, int behind, int late_start) {
  return {{"name", name},
          {"restarts", restarts},
          {"summary",
           {{"frames_offered", published + behind + late_start}, {"frames_published", published},
            {"frames_lost", behind + late_start}, {"frames_behind", behind}, {"frames_late_start", late_start}}}};
}

TEST(ClusterLosses, EdgesBehindOrLateAreOverloadAndTheRunIsNotOk) {
  nlohmann::json summary = {{"fusion", {{"frames_lost", 65}, {"views_missing", 7}}}, {"nodes", nlohmann::json::array()}};
  summary["nodes"].push_back({{"name", "fusion"}, {"restarts", 0}});
  summary["nodes"].push_back(Edge("edge-0", 0, 80, 5, 65));
  summary["nodes"].push_back(Edge("edge-1", 1, 100, 0, 50));  // restarted: its rejoin is the crash's
  summary["nodes"].push_back(Edge("edge-2", 0, 150, 0, 0));
  summary["nodes"].push_back({{"name", "edge-3"}, {"restarts", 0}});  // stopped while loading: no summary
  const ClusterLosses l = CountClusterLosses(summary, 150, 85);
  ASSERT_EQ(l.edges.size(), 4u);
  EXPECT_EQ(l.edges[0].overload, 70);
  EXPECT_EQ(l.edges[1].overload, 0);
  EXPECT_EQ(l.edges[1].lost, 50);
  EXPECT_EQ(l.edges[2].lost, 0);
  EXPECT_TRUE(l.edges[3].no_summary);
  EXPECT_EQ(l.edges[3].lost, 150);
  EXPECT_EQ(l.overload_lost, 70 + 150);
  EXPECT_FALSE(l.ok());
  EXPECT_EQ(l.fusion_frames_lost, 65);
  std::ostringstream out;
  PrintClusterLosses(l, out);
  EXPECT_NE(out.str().find("frames written 85 of 150 (65 never written)"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("NOT OK: the edges lost 220 frames to overload"), std::string::npos) << out.str();
  EXPECT_EQ(out.str().find("edge-2 "), std::string::npos) << "an edge that lost nothing has no row";
  const nlohmann::json json = LossesJson(l);
  EXPECT_EQ(json["ok"], false);
  EXPECT_EQ(json["overload_lost"], 220);
}

TEST(ClusterLosses, NoLossIsOk) {
  nlohmann::json summary = {{"fusion", {{"frames_lost", 0}}}, {"nodes", {Edge("edge-0", 0, 150, 0, 0)}}};
  const ClusterLosses l = CountClusterLosses(summary, 150, 150);
  EXPECT_TRUE(l.ok());
  std::ostringstream out;
  PrintClusterLosses(l, out);
  EXPECT_NE(out.str().find("frames: OK"), std::string::npos) << out.str();
}

TEST(ClusterLosses, CountsTheKeypointFilesOfTheRunsFrames) {
  const auto dir = std::filesystem::temp_directory_path() / ("tcap_losses_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  for (const char* name : {"000000.json", "000002.json", "000009.json"}) std::ofstream(dir / name) << "[]";
  EXPECT_EQ(CountWrittenFrames(dir.string(), 5), 2);
  EXPECT_EQ(CountWrittenFrames(dir.string(), 10), 3);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace tcap

#include "orchestration/bench/bench_interaction.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include <chrono>
#include <map>

#include "common/body_model/builtin_model.h"
#include "common/metrics/stopwatch.h"
#include "common/skeleton/layout.h"
#include "fusion/association/four_d_associator.h"
#include "fusion/pipeline/fusion_pipeline.h"
#include "orchestration/bench/bench_total.h"

namespace tcap {

InteractionScore RunInteraction(const BodyModel& model, const TotalWorldOptions& options, bool feedback,
                                int warmup_frames) {
  const TotalWorld world(model, options);
  FusionPipeline pipeline(model, world.cameras(), BodyFeedbackOptions());
  std::vector<OccupancyMap> maps;
  const SkeletonLayout& layout = Body25Layout();
  InteractionScore score;
  std::map<int, int> last_track;  // true person -> track id
  double joint_sum = 0, feedback_sum = 0;
  long joint_count = 0, limbs = 0, wrong = 0;
  for (int t = 0; t < world.frame_count(); ++t) {
    TotalFrame frame = world.Frame(t);
    if (feedback) AttachMaps(maps, &frame.detections);
    const std::vector<Skeleton3D> skeletons = pipeline.Associate(frame.detections);
    if (feedback) {
      const auto t0 = std::chrono::steady_clock::now();
      maps = pipeline.Fit(t, skeletons, {}).maps;
      feedback_sum += MillisecondsSince(t0);
    }
    if (t < warmup_frames) continue;
    const std::vector<int> match = MatchTracksToTruth(skeletons, frame.truth);
    std::vector<bool> seen(frame.truth.size(), false);
    for (size_t s = 0; s < skeletons.size(); ++s) {
      const int p = match[s];
      score.extra_tracks += p < 0;
      if (p < 0) continue;
      seen[p] = true;
      const auto it = last_track.find(p);
      if (it != last_track.end() && it->second != skeletons[s].id) ++score.identity_switches;
      last_track[p] = skeletons[s].id;
      const Eigen::Matrix4Xd& joints = skeletons[s].joints;
      const Eigen::Matrix3Xd& truth = frame.truth[p].body25;
      for (int j = 0; j < 25; ++j) {
        if (joints(3, j) <= 0) continue;
        joint_sum += (joints.col(j).head<3>() - truth.col(j)).norm();
        ++joint_count;
      }
      for (int j = 0; j < 25; ++j) {
        const int parent = layout.parents[j];
        if (parent < 0) continue;
        ++limbs;
        const bool estimated = joints(3, j) > 0 && joints(3, parent) > 0;
        const double length = (truth.col(j) - truth.col(parent)).norm();
        const double error = estimated ? 0.5 * ((joints.col(j).head<3>() - truth.col(j)).norm() +
                                                (joints.col(parent).head<3>() - truth.col(parent)).norm())
                                       : 1e9;
        wrong += error > 0.5 * length;
      }
    }
    for (bool s : seen) {
      score.person_frames += s;
      score.missed += !s;
    }
  }
  score.joint_mm = joint_count ? 1000.0 * joint_sum / joint_count : 0.0;
  score.wrong_limb_rate = limbs ? double(wrong) / limbs : 0.0;
  score.feedback_ms = feedback ? feedback_sum / world.frame_count() : 0.0;
  return score;
}

DetectorErrorModel CloseInteractionDetector() {
  DetectorErrorModel d;
  d.paf_confusion_distance_px = 120.0;
  d.pixel_noise_sigma = 5.0;
  d.miss_rate = 0.1;
  d.false_positive_rate = 0.1;
  return d;
}

std::vector<std::string> InteractionAblationScenarios() { return {"hug", "interaction", "handshake", "crowd", "cross", "enter"}; }

std::vector<InteractionAblationRow> RunInteractionAblation(const BodyModel& model,
                                                           const std::vector<std::string>& scenarios,
                                                           const std::vector<int>& views, int frames, uint64_t seed,
                                                           const DetectorErrorModel& detector) {
  std::vector<InteractionAblationRow> rows;
  for (const std::string& scenario : scenarios) {
    for (int camera_count : views) {
      TotalWorldOptions world;
      world.scenario = scenario;
      world.seed = seed;
      world.frame_count = frames;
      world.body_errors = detector;
      world.rig.camera_count = camera_count;
      InteractionAblationRow row;
      row.scenario = scenario;
      row.views = camera_count;
      row.off = RunInteraction(model, world, false);
      row.on = RunInteraction(model, world, true);
      rows.push_back(row);
    }
  }
  return rows;
}

int RunBenchInteraction(const BenchInteractionArgs& args, std::ostream& out, std::ostream& err) {
  const std::vector<std::string> scenarios =
      args.scenario == "all" ? InteractionAblationScenarios() : std::vector<std::string>{args.scenario};
  for (int v : args.views) {
    if (v < 2) {
      err << "tcap bench interaction: --views needs camera counts of at least 2\n";
      return 2;
    }
  }
  out << fmt::format(
      "bench interaction: seed {}, {} frames per scene; association with and without feedback; detector: PAF "
      "confusion {} px, noise {} px, misses {:.0f} %, false positives {} per joint and view, hidden limbs taken "
      "over {:.0f} %\n",
      args.seed, args.frames, args.detector.paf_confusion_distance_px, args.detector.pixel_noise_sigma,
      100 * args.detector.miss_rate, args.detector.false_positive_rate, 100 * args.detector.hidden_limb_takeover_rate);
  out << fmt::format("{:<12} {:>5} {:<9} {:>9} {:>7} {:>9} {:>11} {:>12} {:>13}\n", "scenario", "views", "feedback",
                     "switches", "missed", "joint mm", "wrong limbs", "feedback ms", "extra tracks");
  try {
    int switches[2] = {0, 0};
    double wrong[2] = {0, 0};
    const std::vector<InteractionAblationRow> rows =
        RunInteractionAblation(BuiltinBodyModel(), scenarios, args.views, args.frames, args.seed, args.detector);
    for (const InteractionAblationRow& row : rows) {
      for (bool feedback : {false, true}) {
        const InteractionScore& s = feedback ? row.on : row.off;
        out << fmt::format("{:<12} {:>5} {:<9} {:>9} {:>7} {:>9.1f} {:>10.2f}% {:>12.2f} {:>13}\n", row.scenario,
                           row.views, feedback ? "on" : "off", s.identity_switches, s.missed, s.joint_mm,
                           100 * s.wrong_limb_rate, s.feedback_ms, s.extra_tracks);
        switches[feedback] += s.identity_switches;
        wrong[feedback] += s.wrong_limb_rate;
      }
    }
    out << fmt::format("total: identity switches {} without feedback, {} with; mean wrong limbs {:.2f} % without, "
                       "{:.2f} % with\n",
                       switches[0], switches[1], 100 * wrong[0] / rows.size(), 100 * wrong[1] / rows.size());
  } catch (const std::exception& e) {
    err << "tcap bench interaction: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

void AddBenchInteractionCommand(CLI::App& bench, CommandAction* action) {
  auto args = std::make_shared<BenchInteractionArgs>();
  CLI::App* cmd = bench.add_subcommand(
      "interaction", "Feedback ablation: association with and without visibility masks on close interaction");
  cmd->add_option("--scenario", args->scenario, "all (hug, interaction, handshake, crowd, cross, enter) or a total-capture scenario")
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed")->capture_default_str();
  cmd->add_option("--frames", args->frames, "Frames")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--views", args->views, "Camera counts to run (each), e.g. 6,8")->delimiter(',')->capture_default_str();
  cmd->add_option("--paf-confusion-px", args->detector.paf_confusion_distance_px,
                  "Detector: joints of two people closer than this get PAFs across them")->capture_default_str();
  cmd->add_option("--pixel-noise", args->detector.pixel_noise_sigma, "Detector: noise sigma (px)")->capture_default_str();
  cmd->add_option("--miss-rate", args->detector.miss_rate, "Detector: miss rate")->capture_default_str();
  cmd->add_option("--false-positives", args->detector.false_positive_rate,
                  "Detector: false positives per joint type and view")->capture_default_str();
  cmd->add_option("--hidden-limb-takeover", args->detector.hidden_limb_takeover_rate,
                  "Detector: probability that a limb whose end another person hides is continued, with a real "
                  "limb's PAF, onto that person's joint nearby")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  cmd->callback([action, args] { *action = [args] { return RunBenchInteraction(*args, std::cout, std::cerr); }; });
}

}  // namespace tcap

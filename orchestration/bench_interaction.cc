#include "orchestration/bench_interaction.h"

#include <fmt/format.h>

#include <map>

#include "common/body_model/builtin_model.h"
#include "common/skeleton/layout.h"
#include "fusion/association/four_d_associator.h"
#include "fusion/feedback/feedback_loop.h"
#include "orchestration/bench_total.h"

namespace tcap {

InteractionScore RunInteraction(const BodyModel& model, const TotalWorldOptions& options, bool feedback,
                                int warmup_frames) {
  const TotalWorld world(model, options);
  FourDAssociator associator(world.cameras(), Body25Layout());
  FittingOptions body_only;
  body_only.run_stage2 = false;
  body_only.threads = 1;
  FeedbackLoop loop(model, world.cameras(), body_only);
  const SkeletonLayout& layout = Body25Layout();
  InteractionScore score;
  std::map<int, int> last_track;  // true person -> track id
  double joint_sum = 0, feedback_sum = 0;
  long joint_count = 0, limbs = 0, wrong = 0;
  for (int t = 0; t < world.frame_count(); ++t) {
    TotalFrame frame = world.Frame(t);
    if (feedback) loop.Attach(&frame.detections);
    const std::vector<Skeleton3D> skeletons = associator.Process(frame.detections);
    if (feedback) {
      loop.Update(skeletons);
      feedback_sum += loop.fit_ms() + loop.render_ms();
    }
    if (t < warmup_frames) continue;
    const std::vector<int> match = MatchTracksToTruth(skeletons, frame.truth);
    std::vector<bool> seen(frame.truth.size(), false);
    for (size_t s = 0; s < skeletons.size(); ++s) {
      const int p = match[s];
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

int RunBenchInteraction(const BenchInteractionArgs& args, std::ostream& out, std::ostream& err) {
  std::vector<std::string> scenarios = {"handshake", "interaction", "crowd", "cross"};
  if (args.scenario != "all") scenarios = {args.scenario};
  out << fmt::format("bench interaction: seed {}, {} frames per scenario; association with and without feedback\n",
                     args.seed, args.frames);
  out << fmt::format("{:<12} {:<9} {:>9} {:>7} {:>9} {:>11} {:>12}\n", "scenario", "feedback", "switches", "missed",
                     "joint mm", "wrong limbs", "feedback ms");
  try {
    for (const std::string& scenario : scenarios) {
      for (bool feedback : {false, true}) {
        TotalWorldOptions world;
        world.scenario = scenario;
        world.seed = args.seed;
        world.frame_count = args.frames;
        const InteractionScore s = RunInteraction(BuiltinBodyModel(), world, feedback);
        out << fmt::format("{:<12} {:<9} {:>9} {:>7} {:>9.1f} {:>10.2f}% {:>12.2f}\n", scenario, feedback ? "on" : "off",
                           s.identity_switches, s.missed, s.joint_mm, 100 * s.wrong_limb_rate, s.feedback_ms);
      }
    }
  } catch (const std::exception& e) {
    err << "tcap bench interaction: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

}  // namespace tcap

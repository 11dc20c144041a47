#include "orchestration/bench/bench_hands.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include <optional>
#include <stdexcept>

#include "common/body_model/builtin_model.h"
#include "common/metrics/latency.h"
#include "edge/bootstrap/part_bootstrapper.h"
#include "synthetic/synthetic_part_backends.h"
#include "fusion/association/four_d_associator.h"
#include "fusion/fitting/total_fitter.h"
#include "orchestration/bench/bench_total.h"
#include "orchestration/process/progress.h"

namespace tcap {
namespace {

/// The tracked people as view v sees them: their skeletons and the detections associated there.
std::vector<PersonInView> PeopleInView(const std::vector<Skeleton3D>& skeletons,
                                       const std::vector<AssociatedDetections>& associated, int v) {
  std::vector<PersonInView> current;
  for (size_t s = 0; s < skeletons.size(); ++s) {
    current.push_back({skeletons[s].id, skeletons[s].joints, associated[s].views[v]});
  }
  return current;
}

/// Each view's tracked people of the last two frames, from which the pipelined edge predicts
/// this frame's (its RoIs cannot wait for this frame's tracks).
class RoiHistory {
 public:
  explicit RoiHistory(int views) : last_(views), before_(views) {}

  /// The people whose RoIs view v searches this frame, given its tracks `current`; remembers them.
  std::vector<PersonInView> People(int v, RoiSource rois, const std::vector<PersonInView>& current) {
    const std::vector<PersonInView> people = rois == RoiSource::kSynchronous ? current : PredictPeople(last_[v], before_[v]);
    before_[v] = std::move(last_[v]);
    last_[v] = current;
    return people;
  }

 private:
  std::vector<std::vector<PersonInView>> last_, before_;
};

/// Accuracy: does each retained box of view v show the hand (face) of the right person and side?
void ScoreRetained(const std::vector<PartObservation>& observations, const std::vector<PartInView>& view_parts,
                   const std::vector<Skeleton3D>& skeletons, const std::vector<int>& match,
                   const SyntheticPartScene& scene, HandBootstrapResult* result) {
  for (const PartObservation& o : observations) {
    const bool face = o.part == BodyPart::kFace;
    const int dominant = scene.Dominant(o.box, face);
    int truth = -1;
    for (size_t s = 0; s < skeletons.size(); ++s) {
      if (skeletons[s].id == o.person_id) truth = match[s];
    }
    const bool correct = dominant >= 0 && truth >= 0 && view_parts[dominant].person == truth &&
                         view_parts[dominant].part == o.part;
    (face ? result->faces_retained : result->hands_retained) += 1;
    (face ? result->faces_correct : result->hands_correct) += correct;
  }
}

/// Counts the detectable hands and faces of tracked people in one view (recall's denominator).
void CountDetectable(const std::vector<PartInView>& view_parts, const std::vector<int>& match,
                     HandBootstrapResult* result) {
  for (const PartInView& p : view_parts) {
    if (!p.detectable) continue;
    bool tracked = false;
    for (int m : match) tracked = tracked || m == p.person;
    if (tracked) (p.part == BodyPart::kFace ? result->faces_detectable : result->hands_detectable) += 1;
  }
}

/// 3D errors of the fitted hands and faces, summed over the scored person-frames.
struct PartErrorSums {
  ErrorSum hands, face;

  /// Every fitted person matched to a true one.
  void Add(const BodyModel& model, const std::vector<FittedBody>& fitted, const std::vector<int>& match,
           const std::vector<TotalTruth>& truths) {
    const ModelKeypoints& k = model.keypoints();
    for (size_t s = 0; s < fitted.size(); ++s) {
      if (match[s] < 0) continue;
      const TotalTruth& truth = truths[match[s]];
      hands.Add(model.Points(fitted[s].params, k.left_hand), truth.left_hand);
      hands.Add(model.Points(fitted[s].params, k.right_hand), truth.right_hand);
      face.Add(model.Points(fitted[s].params, k.face68), truth.face68);
    }
  }
};

}  // namespace

HandBootstrapResult RunHandBootstrap(const BodyModel& model, const HandBootstrapRun& run) {
  const TotalWorld world(model, run.world);
  FourDAssociator associator(world.cameras(), Body25Layout());
  TotalFitter fitter(model, world.cameras(), run.fitting);
  const PartBootstrapper bootstrapper(model, run.bootstrap);
  SyntheticPartBackends backends(run.world.part_errors, SyntheticHandDetectorErrors{}, run.world.seed);
  const int views = static_cast<int>(world.cameras().size());
  LatencyWindow own(static_cast<size_t>(world.frame_count()) * views);
  HandBootstrapResult result;
  PartErrorSums errors;
  RoiHistory history(views);
  std::optional<ProgressBar> bar;
  if (!run.progress.empty()) bar.emplace(run.progress, world.frame_count());
  for (int t = 0; t < world.frame_count(); ++t) {
    if (bar) bar->Update(t);
    const TotalFrame frame = world.Frame(t);
    std::vector<AssociatedDetections> associated;
    const std::vector<Skeleton3D> skeletons = associator.Process(frame.detections, nullptr, &associated);
    const std::vector<int> match = MatchTracksToTruth(skeletons, frame.truth);
    std::vector<PartObservation> parts;
    const bool scored = t >= run.warmup_frames;
    for (int v = 0; v < views; ++v) {
      const std::vector<PersonInView> people = history.People(v, run.rois, PeopleInView(skeletons, associated, v));
      backends.scene.SetView(t, v, &frame.view_parts[v]);
      BootstrapStats stats;
      const std::vector<PartObservation> observations =
          bootstrapper.Run(world.cameras()[v], ViewFrame{t, v, nullptr}, people, backends.Backends(), &stats);
      own.Add(stats.OwnMs());
      parts.insert(parts.end(), observations.begin(), observations.end());
      if (!scored) continue;
      ScoreRetained(observations, frame.view_parts[v], skeletons, match, backends.scene, &result);
      CountDetectable(frame.view_parts[v], match, &result);
    }
    const std::vector<FittedBody> fitted = fitter.Fit(skeletons, parts);
    if (scored) errors.Add(model, fitted, match, frame.truth);
  }
  if (bar) bar->Finish();
  result.hand_mm = errors.hands.MeanMm();
  result.face_mm = errors.face.MeanMm();
  const LatencySummary s = own.Summary();
  result.own_ms_median = s.p50;
  result.own_ms_p90 = s.p90;
  return result;
}

int RunBenchHands(const BenchHandsArgs& args, std::ostream& out, std::ostream& err) {
  std::vector<std::string> scenarios = HandScenarioNames();
  if (args.scenario != "all") scenarios = {args.scenario};
  const BodyModel& model = BuiltinBodyModel();
  out << fmt::format("bench hands: seed {}, {} frames per scenario at 25 fps, model {}\n", args.seed, args.frames,
                     model.name());
  out << fmt::format("{:<10} {:<22} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>11}\n", "scenario", "method", "hand acc",
                     "recall", "hand mm", "face acc", "recall", "face mm", "edge ms/view");
  try {
    for (const std::string& scenario : scenarios) {
      struct Method {
        const char* name;
        BootstrapMode mode;
        RoiSource rois;
      };
      for (const Method& m : {Method{"per-wrist baseline", BootstrapMode::kPerWristBaseline, RoiSource::kSynchronous},
                              Method{"double-check, sync", BootstrapMode::kDoubleCheck, RoiSource::kSynchronous},
                              Method{"double-check, pipelined", BootstrapMode::kDoubleCheck, RoiSource::kPipelined}}) {
        HandBootstrapRun run;
        run.world.scenario = scenario;
        run.world.seed = args.seed;
        run.world.frame_count = args.frames;
        run.bootstrap.mode = m.mode;
        run.rois = m.rois;
        run.fitting.threads = 1;
        run.progress = fmt::format("bench hands {} {}", scenario, m.name);
        const HandBootstrapResult r = RunHandBootstrap(model, run);
        out << fmt::format("{:<10} {:<22} {:>8.1f}% {:>8.1f}% {:>9.1f} {:>8.1f}% {:>8.1f}% {:>9.1f} {:>5.3f} (p90 {:.3f})\n",
                           scenario, m.name, 100 * r.HandAccuracy(), 100 * r.HandRecall(), r.hand_mm,
                           100 * r.FaceAccuracy(), 100 * r.FaceRecall(), r.face_mm, r.own_ms_median, r.own_ms_p90);
      }
    }
  } catch (const std::exception& e) {
    err << "tcap bench hands: " << e.what() << "\n";
    return 2;
  }
  out << "acc: retained hands (faces) showing the right person's right part; recall: of the detectable ones; "
         "mm: 3D error after the two-stage fit; edge ms: RoIs + scores + NMS per view, networks excluded\n";
  return 0;
}

void AddBenchHandsCommand(CLI::App& bench, CommandAction* action) {
  auto args = std::make_shared<BenchHandsArgs>();
  CLI::App* cmd = bench.add_subcommand(
      "hands", "Hand and face bootstrapping (RoIs, double-check NMS) vs a per-wrist baseline on hard synthetic scenes");
  cmd->add_option("--scenario", args->scenario, "all, handshake, clap, cross or small")->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed of shapes and detector noise")->capture_default_str();
  cmd->add_option("--frames", args->frames, "Frames per scenario at 25 fps")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->callback([action, args] { *action = [args] { return RunBenchHands(*args, std::cout, std::cerr); }; });
}

}  // namespace tcap

#include "orchestration/bench/bench_total.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include <chrono>
#include <optional>
#include <stdexcept>

#include "common/body_model/builtin_model.h"
#include "common/body_model/smplx_file.h"
#include "common/metrics/latency.h"
#include "common/skeleton/body25.h"
#include "fusion/association/four_d_associator.h"
#include "fusion/fitting/total_fitter.h"
#include "fusion/output/smpl_writer.h"
#include "eval/track_matching.h"
#include "orchestration/process/progress.h"
#include "common/metrics/stopwatch.h"

namespace tcap {
namespace {

constexpr double kMatchDistance = 0.5;  // m between pelvises to call a track that person

}  // namespace

std::vector<int> MatchTracksToTruth(const std::vector<Skeleton3D>& skeletons, const std::vector<TotalTruth>& truth) {
  std::vector<Eigen::Matrix3Xd> body25;
  body25.reserve(truth.size());
  for (const TotalTruth& person : truth) body25.push_back(person.body25);
  return MatchTracksToTruth(skeletons, body25, kMatchDistance);
}

namespace {

double Median(const LatencyWindow& w) { return w.Summary().p50; }

/// The track of every true person in this frame (-1: none), from the skeletons' match.
std::vector<int> TrackOfPerson(const std::vector<int>& match, const std::vector<Skeleton3D>& skeletons, size_t people) {
  std::vector<int> track_of_person(people, -1);
  for (size_t s = 0; s < match.size(); ++s) {
    if (match[s] >= 0) track_of_person[match[s]] = skeletons[s].id;
  }
  return track_of_person;
}

/// Routes each part to the track of its true person (the edge's bootstrapping does this
/// live); parts of untracked people are dropped.
std::vector<PartObservation> RouteParts(const std::vector<PartObservation>& observed,
                                        const std::vector<int>& track_of_person) {
  std::vector<PartObservation> parts;
  for (const PartObservation& part : observed) {
    const int track = track_of_person[part.person_id];
    if (track < 0) continue;
    parts.push_back(part);
    parts.back().person_id = track;
  }
  return parts;
}

/// Feeds the fitted wrists and head back into the tracked skeletons.
void RefineTracks(const BodyModel& model, const std::vector<FittedBody>& fitted, FourDAssociator* associator) {
  for (const FittedBody& f : fitted) {
    const auto [joints, refine] = RefinedExtremities(model, f);
    associator->RefineJoints(f.id, joints, refine);
  }
}

/// Writes frame t's fitted bodies as <folder>/smpl/NNNNNN.json.
void WriteFitted(const BodyModel& model, const std::vector<FittedBody>& fitted, const std::string& folder, int t) {
  std::vector<FittedPerson> people;
  for (const FittedBody& f : fitted) people.push_back({f.id, f.params, model.Pose(f.params, false).joints, {}});
  WriteSmplFrame(folder, t, people);
}

/// Errors and timings summed over the scored person-frames.
struct CaptureAccumulator {
  ErrorSum body, head, left, right, face, skeleton_body, skeleton_wrist, skeleton_head;
  LatencyWindow stage1, stage2, total, association;
  double total_sum = 0.0;
  long total_count = 0;

  CaptureAccumulator(size_t samples, size_t frames) : stage1(samples), stage2(samples), total(samples), association(frames) {}

  /// The fitted BODY_25 joints and the association's skeleton against the truth, split into head and body.
  void AddBody25(const Eigen::Matrix3Xd& body25, const Skeleton3D& skeleton, const TotalTruth& truth) {
    for (int j = 0; j < 25; ++j) {
      Eigen::Matrix3Xd e = body25.col(j), g = truth.body25.col(j);
      (body25::IsHeadJoint(j) ? head : body).Add(e, g);
      if (skeleton.joints(3, j) > 0) {
        const Eigen::Matrix3Xd x = skeleton.joints.col(j).head<3>();
        if (!body25::IsHeadJoint(j)) skeleton_body.Add(x, g);
        if (body25::IsHeadJoint(j)) skeleton_head.Add(x, g);
        if (j == body25::kRWrist || j == body25::kLWrist) skeleton_wrist.Add(x, g);
      }
    }
  }

  /// One fitted person matched to `truth`: its errors, fitting times and observation counts.
  void AddFitted(const BodyModel& model, const FittedBody& fitted, const Skeleton3D& skeleton,
                 const TotalTruth& truth, TotalCaptureErrors* out) {
    const ModelKeypoints& k = model.keypoints();
    const BodyModelParams& params = fitted.params;
    AddBody25(model.Points(params, k.body25), skeleton, truth);
    left.Add(model.Points(params, k.left_hand), truth.left_hand);
    right.Add(model.Points(params, k.right_hand), truth.right_hand);
    face.Add(model.Points(params, k.face68), truth.face68);
    stage1.Add(fitted.stage1_ms);
    stage2.Add(fitted.stage2_ms);
    total.Add(fitted.stage1_ms + fitted.stage2_ms);
    total_sum += fitted.stage1_ms + fitted.stage2_ms;
    ++total_count;
    out->hand_observations += fitted.hand_views;
    out->face_observations += fitted.face_views;
  }

  /// One scored frame: every fitted person matched to a true one, and the people missed.
  void AddFrame(const BodyModel& model, const TotalFrame& frame, const std::vector<int>& match,
                const std::vector<Skeleton3D>& skeletons, const std::vector<FittedBody>& fitted,
                TotalCaptureErrors* out) {
    int matched = 0;
    for (size_t s = 0; s < fitted.size(); ++s) {
      if (match[s] < 0) continue;
      ++matched;
      AddFitted(model, fitted[s], skeletons[s], frame.truth[match[s]], out);
    }
    out->person_frames += matched;
    out->missed_person_frames += static_cast<long>(frame.truth.size()) - matched;
  }

  /// The mean errors and the timing medians into `out`.
  void Summarize(TotalCaptureErrors* out) const {
    out->body_mm = body.MeanMm();
    out->head_mm = head.MeanMm();
    out->left_hand_mm = left.MeanMm();
    out->right_hand_mm = right.MeanMm();
    out->face_mm = face.MeanMm();
    out->skeleton_body_mm = skeleton_body.MeanMm();
    out->skeleton_wrist_mm = skeleton_wrist.MeanMm();
    out->skeleton_head_mm = skeleton_head.MeanMm();
    out->stage1_ms_median = Median(stage1);
    out->stage2_ms_median = Median(stage2);
    out->total_ms_median = Median(total);
    out->total_ms_mean = total_count > 0 ? total_sum / total_count : 0.0;
    out->association_ms_median = Median(association);
  }
};

}  // namespace

const char* HandFitModeName(HandFitMode mode) {
  switch (mode) {
    case HandFitMode::kTwoStage: return "two-stage";
    case HandFitMode::kRegressionOnly: return "regression";
    case HandFitMode::kKeypointsOnly: return "keypoints";
  }
  return "unknown";
}

FittingOptions OptionsFor(HandFitMode mode, FittingOptions base) {
  base.hands_from_regression = mode != HandFitMode::kKeypointsOnly;
  base.use_hand_keypoints = mode != HandFitMode::kRegressionOnly;
  return base;
}

TotalCaptureErrors RunTotalCapture(const BodyModel& model, const TotalCaptureRun& run) {
  const TotalWorld world(model, run.world);
  FourDAssociator associator(world.cameras(), Body25Layout());
  TotalFitter fitter(model, world.cameras(), OptionsFor(run.mode, run.fitting));
  CaptureAccumulator acc(static_cast<size_t>(world.frame_count()) * world.person_count(), world.frame_count());
  TotalCaptureErrors out;
  std::optional<ProgressBar> bar;
  if (!run.progress.empty()) bar.emplace(run.progress, world.frame_count());
  for (int t = 0; t < world.frame_count(); ++t) {
    if (bar) bar->Update(t);
    const TotalFrame frame = world.Frame(t);
    const auto start = std::chrono::steady_clock::now();
    const std::vector<Skeleton3D> skeletons = associator.Process(frame.detections);
    acc.association.Add(MillisecondsSince(start));
    const std::vector<int> match = MatchTracksToTruth(skeletons, frame.truth);
    const std::vector<PartObservation> parts =
        RouteParts(frame.parts, TrackOfPerson(match, skeletons, frame.truth.size()));
    const std::vector<FittedBody> fitted = fitter.Fit(skeletons, parts);
    if (run.refine_extremities) RefineTracks(model, fitted, &associator);
    if (!run.smpl_out.empty()) WriteFitted(model, fitted, run.smpl_out, t);
    if (t < run.warmup_frames) continue;
    acc.AddFrame(model, frame, match, skeletons, fitted, &out);
  }
  if (bar) bar->Finish();
  acc.Summarize(&out);
  return out;
}

namespace {

/// The hand-fitting modes `name` asks for ("all": the three-way ablation), or empty for an unknown name.
std::vector<HandFitMode> ParseModes(const std::string& name) {
  if (name == "all") return {HandFitMode::kRegressionOnly, HandFitMode::kKeypointsOnly, HandFitMode::kTwoStage};
  std::vector<HandFitMode> modes;
  for (HandFitMode m : {HandFitMode::kTwoStage, HandFitMode::kRegressionOnly, HandFitMode::kKeypointsOnly}) {
    if (name == HandFitModeName(m)) modes = {m};
  }
  return modes;
}

/// Runs the capture once per mode, after a line describing the world (the two-stage run
/// writes the SMPL output).
/// @throws what TotalWorld and RunTotalCapture throw.
std::vector<std::pair<HandFitMode, TotalCaptureErrors>> RunModes(const BodyModel& model, const BenchTotalArgs& args,
                                                                 const std::vector<HandFitMode>& modes,
                                                                 std::ostream& out) {
  TotalCaptureRun run;
  run.world.scenario = args.scenario;
  run.world.seed = args.seed;
  run.world.frame_count = args.frames;
  run.fitting.threads = args.threads;
  std::vector<std::pair<HandFitMode, TotalCaptureErrors>> results;
  const TotalWorld probe(model, run.world);  // validates the scenario and options before the long runs
  out << fmt::format("bench total: scenario {} (seed {}), {} people, {} cameras, {} frames at {} fps, model {}, "
                     "{} fitting thread(s)\n",
                     args.scenario, args.seed, probe.person_count(), probe.cameras().size(), args.frames,
                     run.world.fps, model.name(), args.threads);
  run.refine_extremities = args.refine_extremities;
  for (HandFitMode mode : modes) {
    run.mode = mode;
    run.smpl_out = mode == HandFitMode::kTwoStage ? args.out : std::string();
    run.progress = std::string("bench total ") + HandFitModeName(mode);
    results.emplace_back(mode, RunTotalCapture(model, run));
  }
  return results;
}

/// The MPJPE table, one row per mode, and the last run's skeleton errors and counts.
void PrintTotalResults(const BenchTotalArgs& args, const std::vector<std::pair<HandFitMode, TotalCaptureErrors>>& results,
                       std::ostream& out) {
  out << fmt::format("MPJPE (mm)  {:<11} {:>7} {:>7} {:>9} {:>10} {:>7} | {:>9} {:>9} {:>9}\n", "hands", "body",
                     "head", "left hand", "right hand", "face", "stage1 ms", "stage2 ms", "total ms");
  for (const auto& [mode, e] : results) {
    out << fmt::format("            {:<11} {:>7.1f} {:>7.1f} {:>9.1f} {:>10.1f} {:>7.1f} | {:>9.2f} {:>9.2f} {:>9.2f}\n",
                       HandFitModeName(mode), e.body_mm, e.head_mm, e.left_hand_mm, e.right_hand_mm, e.face_mm,
                       e.stage1_ms_median, e.stage2_ms_median, e.total_ms_median);
  }
  const TotalCaptureErrors& last = results.back().second;
  out << fmt::format("input skeleton body joints: {:.1f} mm, wrists {:.1f} mm, head {:.1f} mm (fitted wrists and head fed "
                     "back: {}); {} person-frames fitted, {} missed; {} hand and {} face "
                     "observations used; association {:.2f} ms/frame (median); fitting mean {:.2f} ms/person/frame\n",
                     last.skeleton_body_mm, last.skeleton_wrist_mm, last.skeleton_head_mm,
                     args.refine_extremities ? "yes" : "no", last.person_frames, last.missed_person_frames, last.hand_observations,
                     last.face_observations, last.association_ms_median, last.total_ms_mean);
  out << "timings: median ms per person per frame, one thread; the paper: 150 + 350 ms per frame for 2 people\n";
}

}  // namespace

int RunBenchTotal(const BenchTotalArgs& args, std::ostream& out, std::ostream& err) {
  const std::vector<HandFitMode> modes = ParseModes(args.mode);
  if (modes.empty()) {
    err << "tcap bench total: unknown --mode '" << args.mode << "' (all, two-stage, regression, keypoints)\n";
    return 2;
  }
  std::unique_ptr<BodyModel> loaded;
  try {
    if (!args.smplx_model.empty()) loaded = std::make_unique<BodyModel>(LoadSmplxBodyModel(args.smplx_model));
  } catch (const std::exception& e) {
    err << "tcap bench total: " << e.what() << "\n";
    return 2;
  }
  const BodyModel& model = loaded ? *loaded : BuiltinBodyModel();
  std::vector<std::pair<HandFitMode, TotalCaptureErrors>> results;
  try {
    results = RunModes(model, args, modes, out);
  } catch (const std::exception& e) {
    err << "tcap bench total: " << e.what() << "\n";
    return 2;
  }
  PrintTotalResults(args, results, out);
  return 0;
}

void AddBenchTotalCommand(CLI::App& bench, CommandAction* action) {
  auto args = std::make_shared<BenchTotalArgs>();
  CLI::App* cmd = bench.add_subcommand(
      "total", "Synthetic total capture end to end: MPJPE of body, head, hands, face; fitting ms per person");
  cmd->add_option("--scenario", args->scenario, "gestures (2 people, 6 cameras), interaction (4, 8), crowd (7, 8)")
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed of shapes and detector noise")->capture_default_str();
  cmd->add_option("--frames", args->frames, "Frames at 25 fps")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--mode", args->mode, "all (ablation: regression, keypoints, two-stage) or one of them")
      ->capture_default_str();
  cmd->add_option("--threads", args->threads, "Fitting threads (1 = per-person timing on one core)")
      ->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--smplx-model", args->smplx_model, "An official SMPL-X .npz instead of the built-in model")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out, "Write the two-stage fit as <out>/smpl/000000.json ...");
  cmd->add_flag("!--no-refine", args->refine_extremities,
                "Do not feed the fitted wrists and head back into the tracked skeletons");
  cmd->callback([action, args] { *action = [args] { return RunBenchTotal(*args, std::cout, std::cerr); }; });
}

}  // namespace tcap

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

namespace tcap {
namespace {

constexpr double kMatchDistance = 0.5;  // m between pelvises to call a track that person


struct ErrorSum {
  double sum = 0.0;
  long count = 0;
  void Add(const Eigen::Matrix3Xd& estimate, const Eigen::Matrix3Xd& truth) {
    for (int k = 0; k < truth.cols(); ++k) sum += (estimate.col(k) - truth.col(k)).norm(), ++count;
  }
  double MeanMm() const { return count > 0 ? 1000.0 * sum / count : 0.0; }
};

}  // namespace

std::vector<int> MatchTracksToTruth(const std::vector<Skeleton3D>& skeletons, const std::vector<TotalTruth>& truth) {
  std::vector<Eigen::Matrix3Xd> body25;
  body25.reserve(truth.size());
  for (const TotalTruth& person : truth) body25.push_back(person.body25);
  return MatchTracksToTruth(skeletons, body25, kMatchDistance);
}

namespace {

double Median(LatencyWindow& w) { return w.Summary().p50; }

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
  const ModelKeypoints& k = model.keypoints();
  ErrorSum body, head, left, right, face, skeleton_body, skeleton_wrist, skeleton_head;
  const size_t samples = static_cast<size_t>(world.frame_count()) * world.person_count();
  LatencyWindow stage1(samples), stage2(samples), total(samples), association(world.frame_count());
  TotalCaptureErrors out;
  double total_sum = 0.0;
  long total_count = 0;
  std::optional<ProgressBar> bar;
  if (!run.progress.empty()) bar.emplace(run.progress, world.frame_count());
  for (int t = 0; t < world.frame_count(); ++t) {
    if (bar) bar->Update(t);
    const TotalFrame frame = world.Frame(t);
    const auto start = std::chrono::steady_clock::now();
    const std::vector<Skeleton3D> skeletons = associator.Process(frame.detections);
    association.Add(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    const std::vector<int> match = MatchTracksToTruth(skeletons, frame.truth);
    std::vector<int> track_of_person(frame.truth.size(), -1);
    for (size_t s = 0; s < match.size(); ++s) {
      if (match[s] >= 0) track_of_person[match[s]] = skeletons[s].id;
    }
    // Route each part to the track of its true person (the edge's bootstrapping does this live).
    std::vector<PartObservation> parts;
    for (const PartObservation& part : frame.parts) {
      const int track = track_of_person[part.person_id];
      if (track < 0) continue;
      parts.push_back(part);
      parts.back().person_id = track;
    }
    const std::vector<FittedBody> fitted = fitter.Fit(skeletons, parts);
    if (run.refine_extremities) {
      for (const FittedBody& f : fitted) {
        const auto [joints, refine] = RefinedExtremities(model, f);
        associator.RefineJoints(f.id, joints, refine);
      }
    }
    if (!run.smpl_out.empty()) {
      std::vector<FittedPerson> people;
      for (const FittedBody& f : fitted) people.push_back({f.id, f.params, model.Pose(f.params, false).joints, {}});
      WriteSmplFrame(run.smpl_out, t, people);
    }
    if (t < run.warmup_frames) continue;
    int matched = 0;
    for (size_t s = 0; s < fitted.size(); ++s) {
      if (match[s] < 0) continue;
      ++matched;
      const TotalTruth& truth = frame.truth[match[s]];
      const BodyModelParams& params = fitted[s].params;
      const Eigen::Matrix3Xd body25 = model.Points(params, k.body25);
      for (int j = 0; j < 25; ++j) {
        Eigen::Matrix3Xd e = body25.col(j), g = truth.body25.col(j);
        (body25::IsHeadJoint(j) ? head : body).Add(e, g);
        if (skeletons[s].joints(3, j) > 0) {
          const Eigen::Matrix3Xd x = skeletons[s].joints.col(j).head<3>();
          if (!body25::IsHeadJoint(j)) skeleton_body.Add(x, g);
          if (body25::IsHeadJoint(j)) skeleton_head.Add(x, g);
          if (j == body25::kRWrist || j == body25::kLWrist) skeleton_wrist.Add(x, g);
        }
      }
      left.Add(model.Points(params, k.left_hand), truth.left_hand);
      right.Add(model.Points(params, k.right_hand), truth.right_hand);
      face.Add(model.Points(params, k.face68), truth.face68);
      stage1.Add(fitted[s].stage1_ms);
      stage2.Add(fitted[s].stage2_ms);
      total.Add(fitted[s].stage1_ms + fitted[s].stage2_ms);
      total_sum += fitted[s].stage1_ms + fitted[s].stage2_ms;
      ++total_count;
      out.hand_observations += fitted[s].hand_views;
      out.face_observations += fitted[s].face_views;
    }
    out.person_frames += matched;
    out.missed_person_frames += static_cast<long>(frame.truth.size()) - matched;
  }
  if (bar) bar->Finish();
  out.body_mm = body.MeanMm();
  out.head_mm = head.MeanMm();
  out.left_hand_mm = left.MeanMm();
  out.right_hand_mm = right.MeanMm();
  out.face_mm = face.MeanMm();
  out.skeleton_body_mm = skeleton_body.MeanMm();
  out.skeleton_wrist_mm = skeleton_wrist.MeanMm();
  out.skeleton_head_mm = skeleton_head.MeanMm();
  out.stage1_ms_median = Median(stage1);
  out.stage2_ms_median = Median(stage2);
  out.total_ms_median = Median(total);
  out.total_ms_mean = total_count > 0 ? total_sum / total_count : 0.0;
  out.association_ms_median = Median(association);
  return out;
}

int RunBenchTotal(const BenchTotalArgs& args, std::ostream& out, std::ostream& err) {
  std::vector<HandFitMode> modes;
  if (args.mode == "all") {
    modes = {HandFitMode::kRegressionOnly, HandFitMode::kKeypointsOnly, HandFitMode::kTwoStage};
  } else {
    for (HandFitMode m : {HandFitMode::kTwoStage, HandFitMode::kRegressionOnly, HandFitMode::kKeypointsOnly}) {
      if (args.mode == HandFitModeName(m)) modes = {m};
    }
    if (modes.empty()) {
      err << "tcap bench total: unknown --mode '" << args.mode << "' (all, two-stage, regression, keypoints)\n";
      return 2;
    }
  }
  std::unique_ptr<BodyModel> loaded;
  try {
    if (!args.smplx_model.empty()) loaded = std::make_unique<BodyModel>(LoadSmplxBodyModel(args.smplx_model));
  } catch (const std::exception& e) {
    err << "tcap bench total: " << e.what() << "\n";
    return 2;
  }
  const BodyModel& model = loaded ? *loaded : BuiltinBodyModel();
  TotalCaptureRun run;
  run.world.scenario = args.scenario;
  run.world.seed = args.seed;
  run.world.frame_count = args.frames;
  run.fitting.threads = args.threads;
  std::vector<std::pair<HandFitMode, TotalCaptureErrors>> results;
  try {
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
  } catch (const std::exception& e) {
    err << "tcap bench total: " << e.what() << "\n";
    return 2;
  }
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

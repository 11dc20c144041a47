#include "orchestration/cli.h"

#include <CLI/CLI.hpp>
#include <iostream>

#include "orchestration/bench_association.h"
#include "orchestration/bench_detectors.h"
#include "orchestration/bench_feedback.h"
#include "orchestration/bench_hands.h"
#include "orchestration/bench_interaction.h"
#include "orchestration/bench_process.h"
#include "orchestration/bench_total.h"
#include "orchestration/bench_transport.h"
#include "orchestration/calibration_command.h"
#include "orchestration/dds_args.h"
#include "orchestration/detect_command.h"
#include "orchestration/eval_shelf.h"
#include "orchestration/cluster_render.h"
#include "orchestration/cluster_run.h"
#include "orchestration/command.h"
#include "orchestration/models_command.h"
#include "orchestration/render_command.h"
#include "orchestration/monitor.h"
#include "orchestration/process_command.h"
#include "orchestration/replay.h"
#include "orchestration/report_command.h"

namespace tcap {

int RunCli(int argc, char** argv) {
  CLI::App app{"tcap: multi-person total motion capture from sparse calibrated cameras"};
  app.require_subcommand(1);

  ReplayArgs replay;
  CLI::App* replay_cmd = app.add_subcommand("replay", "Run the body pipeline over a recorded sequence");
  auto* calibration_opt =
      replay_cmd->add_option("--calibration", replay.calibration, "Calibration (4D-association JSON or OpenCV YAML)")
          ->check(CLI::ExistingFile);
  auto* detections_opt =
      replay_cmd
          ->add_option("--detections", replay.detections,
                       "Folder of detections: <camera>.txt (4D-association) or <camera>/*_keypoints.json (OpenPose)")
          ->check(CLI::ExistingDirectory);
  auto* recording_opt =
      replay_cmd->add_option("--recording", replay.recording, "A tcap recording of a live run (holds the rig)")
          ->check(CLI::ExistingFile);
  calibration_opt->needs(detections_opt);
  detections_opt->needs(calibration_opt);
  recording_opt->excludes(calibration_opt)->excludes(detections_opt);
  replay_cmd->add_option("--out", replay.out, "Output folder (keypoints3d/NNNNNN.json are written in it)")->required();
  replay_cmd->add_option("--first-frame", replay.first_frame, "First frame to process")->capture_default_str();
  replay_cmd->add_option("--last-frame", replay.last_frame, "Last frame to process (inclusive, -1 = end)")
      ->capture_default_str();
  replay_cmd->add_option("--fps", replay.options.frame_rate_hz, "Frame rate of the sequence (Hz)")->capture_default_str();
  replay_cmd->add_flag("!--no-smoothing", replay.options.smoothing, "Disable temporal smoothing of the joints");
  replay_cmd->add_flag("--feedback", replay.feedback,
                       "Fit bodies, render visibility masks and weigh the next frame's tracking edges with them (Eq. 6)");
  replay_cmd->add_option("--dump-masks", replay.dump_masks,
                         "With --feedback: write each frame's masks as OpenEXR (tau per person) to DIR/<frame>_<camera>.exr");
  replay_cmd->add_option("--smoothing-cutoff", replay.options.smoothing_filter.min_cutoff_hz,
                         "1-euro filter cutoff at rest (Hz); lower is smoother")->capture_default_str();
  replay_cmd->add_option("--smoothing-beta", replay.options.smoothing_filter.beta,
                         "1-euro filter speed coefficient (s/m); higher follows fast motion better")->capture_default_str();

  CLI::App* eval_cmd = app.add_subcommand("eval", "Score predictions against ground truth");
  eval_cmd->require_subcommand(1);
  EvalShelfArgs shelf;
  std::string frames, head = "frame";
  CLI::App* shelf_cmd = eval_cmd->add_subcommand("shelf", "PCP on the Shelf benchmark (lenient, strict, missed-counts)");
  shelf_cmd->add_option("--gt", shelf.gt_path, "Shelf ground truth (gt.txt layout)")->required()->check(CLI::ExistingFile);
  shelf_cmd->add_option("--pred", shelf.pred_dir, "Prediction folder (keypoints3d/ or the folder holding it)")
      ->required()->check(CLI::ExistingDirectory);
  shelf_cmd->add_option("--frames", frames, "Frame range A:B (inclusive), default all ground-truth frames");
  shelf_cmd->add_option("--head", head, "Head-top model: frame (fitted head frame) or reference (FORMAT.md 7)")
      ->check(CLI::IsMember({"frame", "reference"}))->capture_default_str();
  shelf_cmd->add_option("--json", shelf.json_out, "Also write the report as JSON to this file");
  shelf_cmd->add_flag("--fit-head", shelf.fit_head, "Fit the head-frame model on these frames and print it");

  CLI::App* bench_cmd = app.add_subcommand("bench", "Benchmarks that print timings");
  bench_cmd->require_subcommand(1);
  BenchHandsArgs hands;
  CLI::App* bench_hands = bench_cmd->add_subcommand(
      "hands", "Hand and face bootstrapping (RoIs, double-check NMS) vs a per-wrist baseline on hard synthetic scenes");
  bench_hands->add_option("--scenario", hands.scenario, "all, handshake, clap, cross or small")->capture_default_str();
  bench_hands->add_option("--seed", hands.seed, "Seed of shapes and detector noise")->capture_default_str();
  bench_hands->add_option("--frames", hands.frames, "Frames per scenario at 25 fps")->capture_default_str()->check(CLI::PositiveNumber);
  BenchInteractionArgs interaction;
  CLI::App* bench_interaction = bench_cmd->add_subcommand(
      "interaction", "Feedback ablation: association with and without visibility masks on close interaction");
  bench_interaction->add_option("--scenario", interaction.scenario,
                                "all (hug, interaction, handshake, crowd, cross) or a total-capture scenario")
      ->capture_default_str();
  bench_interaction->add_option("--seed", interaction.seed, "Seed")->capture_default_str();
  bench_interaction->add_option("--frames", interaction.frames, "Frames")->capture_default_str()->check(CLI::PositiveNumber);
  bench_interaction->add_option("--views", interaction.views, "Camera counts to run (each), e.g. 6,8")
      ->delimiter(',')
      ->capture_default_str();
  bench_interaction->add_option("--paf-confusion-px", interaction.detector.paf_confusion_distance_px,
                                "Detector: joints of two people closer than this get PAFs across them")->capture_default_str();
  bench_interaction->add_option("--pixel-noise", interaction.detector.pixel_noise_sigma, "Detector: noise sigma (px)")
      ->capture_default_str();
  bench_interaction->add_option("--miss-rate", interaction.detector.miss_rate, "Detector: miss rate")->capture_default_str();
  bench_interaction->add_option("--false-positives", interaction.detector.false_positive_rate,
                                "Detector: false positives per joint type and view")->capture_default_str();
  BenchTotalArgs total;
  CLI::App* bench_total = bench_cmd->add_subcommand(
      "total", "Synthetic total capture end to end: MPJPE of body, head, hands, face; fitting ms per person");
  bench_total->add_option("--scenario", total.scenario, "gestures (2 people, 6 cameras), interaction (4, 8), crowd (7, 8)")
      ->capture_default_str();
  bench_total->add_option("--seed", total.seed, "Seed of shapes and detector noise")->capture_default_str();
  bench_total->add_option("--frames", total.frames, "Frames at 25 fps")->capture_default_str()->check(CLI::PositiveNumber);
  bench_total->add_option("--mode", total.mode, "all (ablation: regression, keypoints, two-stage) or one of them")
      ->capture_default_str();
  bench_total->add_option("--threads", total.threads, "Fitting threads (1 = per-person timing on one core)")
      ->capture_default_str()->check(CLI::PositiveNumber);
  bench_total->add_option("--smplx-model", total.smplx_model, "An official SMPL-X .npz instead of the built-in model")
      ->check(CLI::ExistingFile);
  bench_total->add_option("--out", total.out, "Write the two-stage fit as <out>/smpl/000000.json ...");
  bench_total->add_flag("!--no-refine", total.refine_extremities,
                        "Do not feed the fitted wrists and head back into the tracked skeletons");
  BenchFeedbackArgs feedback_bench;
  CLI::App* bench_feedback = bench_cmd->add_subcommand(
      "feedback", "Per-frame cost of the feedback masks: posing, rendering, distance transforms, encoding");
  bench_feedback->add_option("--views", feedback_bench.views, "Cameras")->capture_default_str()->check(CLI::Range(1, 64));
  bench_feedback->add_option("--people", feedback_bench.people, "People (at most 7)")
      ->capture_default_str()->check(CLI::Range(1, 7));
  bench_feedback->add_option("--repeats", feedback_bench.repeats, "Frames timed")
      ->capture_default_str()->check(CLI::PositiveNumber);
  bench_feedback->add_option("--seed", feedback_bench.seed, "Seed of the synthetic world")->capture_default_str();
  BenchAssociationArgs bench;
  CLI::App* bench_assoc = bench_cmd->add_subcommand("association", "Per-frame cost of association + triangulation + tracking");
  bench_assoc->add_option("--calibration", bench.calibration, "Calibration file")->required()->check(CLI::ExistingFile);
  bench_assoc->add_option("--detections", bench.detections, "Detections folder")->required()->check(CLI::ExistingDirectory);
  bench_assoc->add_option("--repeats", bench.repeats, "Passes over the sequence")->capture_default_str();
  BenchTransportArgs transport;
  CLI::App* bench_transport =
      bench_cmd->add_subcommand("transport", "Latency the DDS path adds to the pipeline (synthetic rig, loopback), vs ddsperf");
  bench_transport->add_option("--cameras", transport.cameras, "Cameras, one edge node each")
      ->check(CLI::Range(1, 64))->capture_default_str();
  bench_transport->add_option("--people", transport.people, "People in the synthetic world")
      ->check(CLI::Range(1, 10))->capture_default_str();
  bench_transport->add_option("--fps", transport.fps, "Frame rate of every edge (Hz)")
      ->check(CLI::PositiveNumber)->capture_default_str();
  bench_transport->add_option("--seconds", transport.seconds, "Length of each run (s)")
      ->check(CLI::PositiveNumber)->capture_default_str();
  bench_transport->add_option("--repeats", transport.repeats, "Independent runs")
      ->check(CLI::PositiveNumber)->capture_default_str();
  bench_transport->add_option("--domain", transport.domain, "DDS domain id (-1: derived from the process id)")
      ->check(CLI::Range(-1, 231))->capture_default_str();
  bench_transport->add_option("--ddsperf-seconds", transport.ddsperf_seconds,
                              "Length of each ddsperf ping-pong (s, 0: skip; statistics start after 2 s)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();

  BenchDetectorsArgs detectors_bench;
  CLI::App* bench_detectors = bench_cmd->add_subcommand(
      "detectors", "Per-view edge latency of the real networks (2 people: body, 4 hands, 2 faces) per network");
  bench_detectors->add_option("--repeats", detectors_bench.repeats, "Timed runs per configuration (median)")
      ->capture_default_str()->check(CLI::PositiveNumber);
  bench_detectors->add_option("--image", detectors_bench.image, "A photo instead of the built-in two-person crop")
      ->check(CLI::ExistingFile);
  bench_detectors->add_option("--models", detectors_bench.models, "Model folder")->capture_default_str();
  bench_detectors->add_option("--search-interval", detectors_bench.search_interval,
                              "Video rows: frames between searches of a hand or head RoI where nothing is tracked")
      ->capture_default_str();

  DetectArgs detect;
  CLI::App* detect_cmd = app.add_subcommand("detect", "Run the edge networks on one image and draw what they find");
  detect_cmd->add_option("IMAGE", detect.image, "The photo")->required();
  detect_cmd->add_option("--out", detect.out, "Overlay PNG to write")->required();
  detect_cmd->add_option("--models", detect.models, "Model folder (tcap models import)")->capture_default_str();
  detect_cmd->add_option("--body", detect.body, "MoveNet input")->check(CLI::IsMember({"256", "384x640"}))
      ->capture_default_str();
  detect_cmd->add_option("--hands", detect.hands, "Hand landmark network")->check(CLI::IsMember({"full", "lite"}))
      ->capture_default_str();
  detect_cmd->add_flag("!--no-rotation", detect.rotation_pass, "Skip the hand network's turned second pass");
  detect_cmd->add_flag("!--no-palm", detect.palm_detector, "Use the wrist RoIs as hand boxes (no palm detector)");
  detect_cmd->add_flag("!--no-faces", detect.faces, "Skip the dlib face backend");
  detect_cmd->add_option("--json", detect.json, "Also write the detections as JSON");

  ClusterRunArgs cluster;
  CLI::App* cluster_cmd = app.add_subcommand("cluster", "Run a whole rig on this machine from its cluster config");
  cluster_cmd->add_option("--config", cluster.config, "Cluster YAML (see orchestration/configs/)")
      ->required()->check(CLI::ExistingFile);
  cluster_cmd->add_option("--out", cluster.out, "Output folder: keypoints3d/, logs/, run.tcaprec, summary.json")
      ->required();
  cluster_cmd->add_option("--frames", cluster.frames, "Frames to run (overrides the config)");
  // `render` uses --config too; --out is then not needed.
  cluster_cmd->get_option("--out")->required(false);
  bool compose = false, kubernetes = false;
  CLI::App* render_cmd = cluster_cmd->add_subcommand("render", "Print the deployment files for the config's rig");
  auto* compose_flag = render_cmd->add_flag("--compose", compose, "docker compose file");
  render_cmd->add_flag("--kubernetes", kubernetes, "Kubernetes manifests")->excludes(compose_flag);

  MonitorArgs monitor;
  CLI::App* monitor_cmd = app.add_subcommand("monitor", "Live per-node health table of a running cluster");
  monitor_cmd->add_flag("--once", monitor.once, "Print the table once and exit (1 if no node reported)");
  monitor_cmd->add_option("--wait", monitor.wait_s, "With --once: longest wait for reports (s)")
      ->check(CLI::Range(0.0, 3600.0))->capture_default_str();
  AddDdsFlags(*monitor_cmd, &monitor.dds);

  ModelsImportArgs models_import;
  CLI::App* models_cmd = app.add_subcommand("models", "Detector networks: import the npm TF.js models as ONNX");
  models_cmd->require_subcommand(1);
  CLI::App* import_cmd = models_cmd->add_subcommand("import", "Convert the recipes' models into a model folder");
  import_cmd->add_option("--recipes", models_import.recipes, "Recipes JSON")->capture_default_str();
  import_cmd->add_option("--npm", models_import.npm, "node_modules folder of scripts/fetch_models.sh")->required();
  import_cmd->add_option("--out", models_import.out, "Model folder (<name>.onnx + <name>.json)")->required();
  import_cmd->add_option("--only", models_import.only, "Import only this recipe");
  import_cmd->add_flag("--force", models_import.force, "Convert even when up to date");

  // Commands that register themselves (command.h) set this when parsed.
  CommandAction action;
  AddProcessCommand(app, &action);
  AddBenchProcessCommand(*bench_cmd, &action);
  AddCalibrationCommand(app, &action);
  AddRenderCommand(app, &action);
  AddReportCommand(app, &action);

  CLI11_PARSE(app, argc, argv);
  if (action) return action();
  if (monitor_cmd->parsed()) return RunMonitor(monitor, std::cout, std::cerr);
  if (detect_cmd->parsed()) return RunDetect(detect, std::cout, std::cerr);
  if (bench_detectors->parsed()) return RunBenchDetectors(detectors_bench, std::cout, std::cerr);
  if (import_cmd->parsed()) return RunModelsImport(models_import, std::cout, std::cerr);
  if (render_cmd->parsed()) {
    if (!compose && !kubernetes) {
      std::cerr << "tcap cluster render: choose --compose or --kubernetes\n";
      return 2;
    }
    try {
      const ClusterConfig config = LoadClusterConfig(cluster.config);
      std::cout << (compose ? RenderCompose(config) : RenderKubernetes(config));
      return 0;
    } catch (const std::exception& e) {
      std::cerr << "tcap cluster render: " << e.what() << "\n";
      return 2;
    }
  }
  if (cluster_cmd->parsed()) {
    if (cluster.out.empty()) {
      std::cerr << "tcap cluster: --out is required\n";
      return 2;
    }
    return RunCluster(cluster, std::cout, std::cerr);
  }
  if (bench_assoc->parsed()) return RunBenchAssociation(bench, std::cout, std::cerr);
  if (bench_total->parsed()) return RunBenchTotal(total, std::cout, std::cerr);
  if (bench_feedback->parsed()) return RunBenchFeedback(feedback_bench, std::cout, std::cerr);
  if (bench_hands->parsed()) return RunBenchHands(hands, std::cout, std::cerr);
  if (bench_interaction->parsed()) return RunBenchInteraction(interaction, std::cout, std::cerr);
  if (bench_transport->parsed()) return RunBenchTransport(transport, std::cout, std::cerr);
  if (replay_cmd->parsed()) {
    if (replay.recording.empty() && replay.detections.empty()) {
      std::cerr << "tcap replay: give --calibration and --detections, or --recording\n";
      return 2;
    }
    return RunReplay(replay, std::cout, std::cerr);
  }
  if (shelf_cmd->parsed()) {
    if (!frames.empty()) {
      const auto colon = frames.find(':');
      try {
        if (colon == std::string::npos) throw std::invalid_argument(frames);
        shelf.first_frame = colon == 0 ? 0 : std::stoi(frames.substr(0, colon));
        shelf.last_frame = colon + 1 == frames.size() ? -1 : std::stoi(frames.substr(colon + 1));
      } catch (const std::exception&) {
        std::cerr << "tcap eval shelf: --frames expects A:B (e.g. 0:149), got '" << frames << "'\n";
        return 2;
      }
    }
    shelf.head = head == "reference" ? HeadModelKind::kReference : HeadModelKind::kHeadFrame;
    return RunEvalShelf(shelf, std::cout, std::cerr);
  }
  return 0;
}

}  // namespace tcap

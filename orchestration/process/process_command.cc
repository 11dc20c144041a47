#include "orchestration/nodes/option_checks.h"
#include "orchestration/process/process_command.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <future>
#include <set>
#include <thread>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "common/body_model/builtin_model.h"
#include "common/dds/convert.h"
#include "common/io/calibration_io.h"
#include "common/io/keypoints3d_io.h"
#include "orchestration/process/run_manifest.h"
#include "common/metrics/latency.h"
#include "common/recording/recording_writer.h"
#include "edge/capture/image_sequence_source.h"
#include "edge/capture/offset_frame_source.h"
#include "edge/capture/video_file_source.h"
#include "edge/node/edge_pipeline.h"
#include "common/dds/mask_message.h"
#include "fusion/output/smpl_writer.h"
#include "fusion/pipeline/fusion_pipeline.h"
#include "orchestration/nodes/camera_edge_setup.h"
#include "orchestration/process/camera_inputs.h"
#include "orchestration/nodes/node_commands.h"
#include "orchestration/process/progress.h"
#include "orchestration/cli/render_command.h"
#include "orchestration/cli/report_command.h"
#include "common/metrics/stopwatch.h"

namespace tcap {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;


// The exchanges between edges and fusion, exactly as the cluster makes them: through the
// DDS message conversion (32-bit floats on the wire), so both give the same values.
ViewDetections ViewThroughWire(const ViewDetections& view, const SkeletonLayout& layout) {
  dds::DetectionsMessage message;
  message.layout = layout.name;
  message.view = view;
  return dds::FromWire(*dds::ToWire(message)).view;
}

std::vector<Skeleton3D> SkeletonsThroughWire(const std::vector<Skeleton3D>& people, const SkeletonLayout& layout) {
  dds::SkeletonsMessage message;
  message.layout = layout.name;
  message.persons = people;
  return dds::FromWire(*dds::ToWire(message)).persons;
}

std::vector<PartObservation> PartsThroughWire(const std::vector<PartObservation>& parts, int camera, int64_t frame) {
  dds::PartObservationsMessage message;
  message.header.camera_id = camera;
  message.header.frame_id = static_cast<uint64_t>(frame);
  message.parts = parts;
  return dds::FromWire(*dds::ToWire(message)).parts;
}

/// A fitted frame's map as the edge of camera `index` rebuilds it from the mask it receives.
OccupancyMap MapThroughMask(const OccupancyMap& map, const Camera& camera, int index, int64_t frame) {
  dds::Header header;
  header.camera_id = index;
  header.frame_id = static_cast<uint64_t>(frame);
  return OccupancyFromMask(dds::FromWire(*dds::ToWire(MaskFromOccupancy(map, camera, header))));
}

/// One camera of the run.
struct ProcessCamera {
  CameraInput input;
  const CameraDetectionSource* source = nullptr;  ///< owned by `edge`
  std::unique_ptr<EdgePipeline> edge;
  std::optional<double> fps;  ///< the video's, when it states one
  LatencyWindow detect_ms{100000}, bootstrap_ms{100000};
  int64_t parts = 0, frames_bootstrapped = 0;
};

std::unique_ptr<FrameSource> OpenInput(const CameraInput& input, std::optional<double>* fps) {
  std::unique_ptr<FrameSource> frames;
  if (input.kind == "video") {
    auto video = std::make_unique<VideoFileSource>(input.path);
    *fps = video->fps();
    frames = std::move(video);
  } else {
    frames = std::make_unique<ImageSequenceSource>(input.path);
  }
  if (input.offset > 0) frames = std::make_unique<OffsetFrameSource>(std::move(frames), input.offset);
  return frames;
}

CameraNetworks NetworksOf(const DetectorsConfig& d) {
  CameraNetworks n;
  if (!d.models.empty()) n.models = d.models;
  n.body_model = d.body;
  n.hand_model = d.hand;
  n.palm_detector = d.palm;
  n.palm_model = d.palm_model;
  n.track = d.track;
  n.search_interval = d.search_interval;
  return n;
}

/// Runs `work(c)` for every camera, at most `threads` at once.
template <class Work>
void ForEachCamera(size_t cameras, int threads, Work work) {
  std::vector<std::future<void>> running;
  for (size_t c = 0; c < cameras; ++c) {
    if (static_cast<int>(running.size()) >= threads) {
      running.front().get();
      running.erase(running.begin());
    }
    running.push_back(std::async(std::launch::async, [&work, c] { work(c); }));
  }
  for (auto& r : running) r.get();  // rethrows a camera's failure
}

/// One run: the rig, its cameras' pipelines and fusion's, and the outputs.
class ProcessRun {
 public:
  ProcessRun(const ProcessArgs& args, std::ostream& out, std::ostream& err);
  int Run();

 private:
  void OpenCameras(PartMode mode);
  int FrameRange();
  void WriteManifest(int frames);
  std::vector<ViewDetections> EdgeStage(int frame);
  void PartStage(int frame, std::vector<std::vector<PartObservation>>* parts);
  void FitFrame(int frame, const std::vector<Skeleton3D>& people, const std::vector<std::vector<PartObservation>>& parts);
  void RecordFrame(int frame, const std::vector<ViewDetections>& views,
                   const std::vector<std::vector<PartObservation>>& parts, const std::vector<Skeleton3D>& people);
  int Finish(int frames, double seconds);
  /// The quality report and the pictures of the finished run, as asked.
  int LookAtTheRun();

  const ProcessArgs& args_;
  std::ostream& out_;
  std::ostream& err_;
  std::vector<Camera> cameras_;
  std::vector<ProcessCamera> rig_;
  PartMode mode_ = PartMode::kOff;
  int threads_ = 1;
  double fps_ = 25;
  std::unique_ptr<FusionPipeline> fusion_;
  std::vector<OccupancyMap> masks_;  ///< the last fit's maps as the edges rebuild them
  RecordingWriter recorder_;
  std::set<int> ids_;
  int64_t frames_with_people_ = 0, smpl_frames_ = 0, hand_views_ = 0, face_views_ = 0;
  LatencyWindow associate_ms_{100000}, fit_ms_{100000};
};

ProcessRun::ProcessRun(const ProcessArgs& args, std::ostream& out, std::ostream& err)
    : args_(args), out_(out), err_(err) {}

void ProcessRun::OpenCameras(PartMode mode) {
  out_ << "tcap process: " << cameras_.size() << " cameras from " << args_.calibration << "\n";
  const std::vector<CameraInput> inputs = MatchCameraInputs(cameras_, args_.inputs, args_.offsets, out_);
  const CameraNetworks networks = NetworksOf(args_.detectors);
  rig_ = std::vector<ProcessCamera>(cameras_.size());
  for (size_t c = 0; c < cameras_.size(); ++c) {
    ProcessCamera& camera = rig_[c];
    camera.input = inputs[c];
    CameraEdgeSources sources = OpenCameraEdge(cameras_[c], static_cast<int>(c), OpenInput(inputs[c], &camera.fps),
                                               networks, mode != PartMode::kOff, err_);
    camera.source = sources.detections.get();
    EdgePipelineOptions options;
    options.camera_index = static_cast<int>(c);
    options.parts = mode;
    camera.edge = std::make_unique<EdgePipeline>(options, cameras_[c], std::move(sources.detections),
                                                 std::move(sources.parts));
  }
}

int ProcessRun::FrameRange() {
  int shortest = std::numeric_limits<int>::max();
  std::string shortest_name;
  bool unequal = false;
  for (size_t c = 0; c < rig_.size(); ++c) {
    const int count = rig_[c].edge->FrameCount().value_or(0);
    if (shortest != std::numeric_limits<int>::max() && count != shortest) unequal = true;
    if (count < shortest) {
      shortest = count;
      shortest_name = cameras_[c].name();
    }
  }
  if (unequal)
    out_ << fmt::format("tcap process: the inputs have different frame counts (after offsets); stopping at the "
                        "shortest, {} with {} frames\n", shortest_name, shortest);
  const int available = std::max(0, shortest - args_.first_frame);
  return args_.frames < 0 ? available : std::min(args_.frames, available);
}

void ProcessRun::WriteManifest(int frames) {
  RunManifest manifest;
  manifest.calibration = fs::absolute(args_.calibration).string();
  manifest.fps = fps_;
  manifest.first_frame = args_.first_frame;
  manifest.frames = frames;
  for (size_t c = 0; c < rig_.size(); ++c) {
    const FrameFit& fit = rig_[c].source->frame_fit();
    manifest.cameras.push_back({cameras_[c].name(), rig_[c].input.path, rig_[c].input.kind, rig_[c].input.offset,
                                fit.frames.width, fit.frames.height, FrameSizeRuleName(fit.rule)});
  }
  WriteRunManifest(RunManifestPath(args_.out), manifest);
}

// Every camera's frame t: detected, the last fit's priors attached (as the edge applies the
// mask it received), through the wire; pipelined parts bootstrapped from frames t-1, t-2.
std::vector<ViewDetections> ProcessRun::EdgeStage(int frame) {
  std::vector<ViewDetections> views(rig_.size());
  ForEachCamera(rig_.size(), threads_, [&](size_t c) {
    ProcessCamera& camera = rig_[c];
    const auto t0 = Clock::now();
    std::optional<ViewDetections> view = camera.edge->Detect(frame);
    if (view) camera.detect_ms.Add(MillisecondsSince(t0));
    const SkeletonLayout& layout = camera.edge->layout();
    // A frame that did not decode goes on without people (said and counted by the source).
    if (!view) view = ViewDetections::Empty(layout.joint_count(), layout.limb_count());
    if (c < masks_.size()) AttachOccupancy(masks_[c], &*view);
    views[c] = ViewThroughWire(*view, layout);
  });
  return views;
}

void ProcessRun::PartStage(int frame, std::vector<std::vector<PartObservation>>* parts) {
  ForEachCamera(rig_.size(), threads_, [&](size_t c) {
    ProcessCamera& camera = rig_[c];
    const auto t0 = Clock::now();
    std::optional<std::vector<PartObservation>> found = camera.edge->Bootstrap(frame);
    if (!found) return;
    camera.bootstrap_ms.Add(MillisecondsSince(t0));
    ++camera.frames_bootstrapped;
    camera.parts += static_cast<int64_t>(found->size());
    (*parts)[c] = PartsThroughWire(*found, static_cast<int>(c), frame);
  });
}

void ProcessRun::FitFrame(int frame, const std::vector<Skeleton3D>& people,
                          const std::vector<std::vector<PartObservation>>& parts) {
  const auto t0 = Clock::now();
  std::vector<PartObservation> all;
  for (const auto& view : parts) all.insert(all.end(), view.begin(), view.end());
  const FittedFrame fitted = fusion_->Fit(frame, people, all);
  WriteSmplFrame(args_.out, frame, fitted.people);
  ++smpl_frames_;
  hand_views_ += fitted.hand_views;
  face_views_ += fitted.face_views;
  masks_.clear();
  for (size_t c = 0; c < fitted.maps.size(); ++c)
    masks_.push_back(MapThroughMask(fitted.maps[c], cameras_[c], static_cast<int>(c), frame));
  fit_ms_.Add(MillisecondsSince(t0));
}

void ProcessRun::RecordFrame(int frame, const std::vector<ViewDetections>& views,
                             const std::vector<std::vector<PartObservation>>& parts,
                             const std::vector<Skeleton3D>& people) {
  const int64_t capture_ns = static_cast<int64_t>(std::llround((frame - args_.first_frame) * 1e9 / fps_));
  for (size_t c = 0; c < views.size(); ++c) recorder_.Append(static_cast<int>(c), frame, capture_ns, capture_ns, views[c]);
  if (mode_ != PartMode::kOff)
    for (size_t c = 0; c < parts.size(); ++c)
      recorder_.AppendPartObservations(static_cast<int>(c), frame, capture_ns, capture_ns, parts[c]);
  recorder_.Append(frame, capture_ns, capture_ns, people);
  WriteKeypoints3D((fs::path(args_.out) / "keypoints3d" / Keypoints3DFileName(frame)).string(), people);
}

int ProcessRun::Run() {
  const std::optional<PartMode> mode = ParsePartMode(args_.parts);
  if (!mode) throw std::invalid_argument("--parts must be off, sync or pipelined, not '" + args_.parts + "'");
  mode_ = *mode;
  cameras_ = LoadCalibration(args_.calibration);
  RequireTwoCameras(args_.calibration, cameras_.size());
  OpenCameras(mode_);
  const int frames = FrameRange();
  if (frames <= 0) throw std::runtime_error("no frame to process: the inputs end before --first-frame");
  fps_ = args_.fps > 0 ? args_.fps : rig_[0].fps.value_or(25.0);
  threads_ = args_.threads > 0 ? args_.threads : std::max(1u, std::thread::hardware_concurrency());
  FusionPipelineOptions fusion;
  fusion.association.frame_rate_hz = fps_;
  fusion.association.smoothing = args_.smoothing;
  fusion.fit = args_.fit;
  fusion.feedback = args_.feedback;
  fusion.fitting.threads = 1;  // as the fusion node's: one person per thread is the same fit
  fusion_ = std::make_unique<FusionPipeline>(BuiltinBodyModel(), cameras_, fusion);
  fs::create_directories(fs::path(args_.out) / "keypoints3d");
  WriteManifest(frames);
  recorder_.Open((fs::path(args_.out) / "run.tcaprec").string(), cameras_, rig_[0].edge->layout(),
                 RecordingWriterOptions{false});
  ProgressBar progress("process", frames, 10.0);
  const auto start = Clock::now();
  for (int t = args_.first_frame; t < args_.first_frame + frames; ++t) {
    const std::vector<ViewDetections> views = EdgeStage(t);
    std::vector<std::vector<PartObservation>> parts(rig_.size());
    if (mode_ == PartMode::kPipelined) PartStage(t, &parts);
    const auto t0 = Clock::now();
    const std::vector<Skeleton3D> people = fusion_->Associate(views);
    associate_ms_.Add(MillisecondsSince(t0));
    const std::vector<Skeleton3D> sent = SkeletonsThroughWire(people, rig_[0].edge->layout());
    for (ProcessCamera& camera : rig_) camera.edge->AddSkeletons(t, sent);
    if (mode_ == PartMode::kSynchronous) PartStage(t, &parts);
    if (args_.fit) FitFrame(t, people, parts);
    RecordFrame(t, views, parts, people);
    frames_with_people_ += !people.empty();
    for (const Skeleton3D& p : people) ids_.insert(p.id);
    progress.Update(t - args_.first_frame + 1);
  }
  progress.Finish();
  recorder_.Close();
  return Finish(frames, std::chrono::duration<double>(Clock::now() - start).count());
}

int ProcessRun::Finish(int frames, double seconds) {
  SummaryRows cameras;
  for (size_t c = 0; c < rig_.size(); ++c) {
    const ProcessCamera& camera = rig_[c];
    const DetectionSkips skips = camera.edge->skips();
    cameras.push_back({{"name", cameras_[c].name()},
                       {"detect_p50_ms", camera.detect_ms.Summary().p50, 1},
                       {"bootstrap_p50_ms", camera.bootstrap_ms.Summary().p50, 1},
                       {"parts", int64_t{camera.parts}},
                       {"frames_bootstrapped", int64_t{camera.frames_bootstrapped}},
                       {"frames_failed", int64_t{skips.failed}},
                       {"frames_wrong_size", int64_t{skips.wrong_size}},
                       {"size_rule", FrameSizeRuleName(camera.source->frame_fit().rule)},
                       {"input", camera.input.path}});
  }
  const SummaryTable run = {
      {"run", true,
       {{"frames", frames}, {"seconds", seconds, 1}, {"frames_per_second", seconds > 0 ? frames / seconds : 0.0, 2},
        {"frames_with_people", int64_t{frames_with_people_}}, {"ids", static_cast<int64_t>(ids_.size())},
        {"parts", args_.parts}, {"association_p50_ms", associate_ms_.Summary().p50, 1},
        {"fit_p50_ms", fit_ms_.Summary().p50, 1}, {"smpl_frames", int64_t{smpl_frames_}},
        {"fit_hand_views", int64_t{hand_views_}}, {"fit_face_views", int64_t{face_views_}}}}};
  PrintSummaryRows(cameras, out_);
  PrintSummary(run, "tcap process", out_);
  nlohmann::json summary = SummaryJson(run);
  summary["cameras"] = SummaryRowsJson(cameras);
  WriteNodeSummary((fs::path(args_.out) / "summary.json").string(), summary);
  if (frames_with_people_ == 0) {
    err_ << "tcap process: error: no person was found in " << frames
         << " frames: check that the calibration belongs to these videos and that people are in view\n";
    return kExitNoPeople;
  }
  return LookAtTheRun();
}

int ProcessRun::LookAtTheRun() {
  if (args_.report) {
    ReportArgs report;
    report.run_dir = args_.out;
    if (const int code = RunReport(report, out_, err_); code != 0) return code;
  }
  if (args_.render) {
    RenderArgs render;
    render.run_dir = args_.out;
    if (const int code = RunRender(render, out_, err_); code != 0) return code;
  }
  return 0;
}

}  // namespace

int RunProcess(const ProcessArgs& args, std::ostream& out, std::ostream& err) {
  try {
    ProcessRun run(args, out, err);
    return run.Run();
  } catch (const std::exception& e) {
    err << "tcap process: " << e.what() << "\n";
    return 2;
  }
}

void AddProcessCommand(CLI::App& app, CommandAction* action) {
  auto args = std::make_shared<ProcessArgs>();
  CLI::App* cmd = app.add_subcommand(
      "process", "Videos (or image folders) of a calibrated rig in: skeletons, SMPL-X bodies, a recording, a quality "
                 "report and pictures out, in one process");
  cmd->add_option("--calibration", args->calibration, "Calibration (JSON, OpenCV YAML, TOML, Qualisys .qca.txt)")
      ->required()->check(CLI::ExistingFile);
  cmd->add_option("--videos", args->inputs,
                  "A folder of videos or image folders named after the cameras, or one per camera in rig order")
      ->required()->expected(1, -1);
  cmd->add_option("--out", args->out, "Run folder")->required();
  cmd->add_option("--offsets", args->offsets, "Per camera, rig order: rig frame f is the input's frame f + offset")
      ->expected(1, -1)->check(CLI::NonNegativeNumber);
  cmd->add_option("--parts", args->parts, "Hands and faces: off, sync or pipelined")->capture_default_str();
  cmd->add_flag("!--no-fit", args->fit, "Skip the SMPL-X fit (skeletons only)");
  cmd->add_flag("--feedback", args->feedback, "Visibility masks of each fit as the next frame's occupancy priors");
  cmd->add_option("--models", args->detectors.models, "The folder tcap models import wrote (default build/models)");
  cmd->add_option("--body-model", args->detectors.body, "MoveNet input: 256 or 384x640")->capture_default_str();
  cmd->add_option("--hand-model", args->detectors.hand, "Hand landmarks: full or lite")->capture_default_str();
  cmd->add_flag("!--no-palm", args->detectors.palm, "Search hand RoIs without the palm detector");
  cmd->add_option("--fps", args->fps, "Frame rate of the inputs (default: the first video's)")->check(FiniteAbove(0));
  cmd->add_option("--first-frame", args->first_frame, "First rig frame")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd->add_option("--frames", args->frames, "Rig frames to process (default: to the shortest input's end)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--threads", args->threads, "Cameras detected at once (0: one per core)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd->add_flag("!--no-report", args->report, "Skip the quality report");
  cmd->add_flag("!--no-smoothing", args->smoothing, "No temporal smoothing of the tracked joints");
  cmd->add_flag("--render", args->render, "Also write overlay videos, a mosaic and a contact sheet");
  cmd->callback([action, args] {
    *action = [args] {
      PrepareOutputFolder(args->out, "--out");
      return RunProcess(*args, std::cout, std::cerr);
    };
  });
}

}  // namespace tcap

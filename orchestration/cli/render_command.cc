#include "orchestration/cli/render_command.h"

#include <CLI/CLI.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>

#include "common/body_model/builtin_model.h"
#include "common/io/io_error.h"
#include "common/io/keypoints3d_io.h"
#include "orchestration/process/run_manifest.h"
#include "common/recording/recording_reader.h"
#include "edge/capture/frame_source.h"
#include "fusion/output/overlay_drawing.h"
#include "fusion/output/overlay_mosaic.h"
#include "orchestration/process/progress.h"

namespace tcap {
namespace {

namespace fs = std::filesystem;

// The mosaic fits a full-HD screen; the contact sheet a large one.
const cv::Size kMosaicBounds(1920, 1080), kSheetBounds(2400, 1800);
// Frame rate of the videos when the manifest does not know the inputs' one.
constexpr double kFallbackFps = 25.0;

/// Bad input: RunRender reports the message and returns 2.
struct RenderError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// One camera of the run: where its frames come from and how they become overlay images.
struct View {
  const Camera* camera = nullptr;
  RunCameraInput input;
  std::unique_ptr<FrameSource> source;  ///< null when the input cannot be read
  std::string problem;                  ///< why `source` is null
  double fx = 0, fy = 0;                ///< frame pixels -> overlay pixels
  cv::Size size;                        ///< overlay size (even, for the encoders)
  cv::VideoWriter writer;
  int missing = 0;                      ///< frames that could not be read
  std::string first_missing;            ///< the first one's reason
};

/// A writer for `stem`.mp4 (MPEG-4 part 2 through FFmpeg), or `stem`.avi (MJPG, OpenCV's
/// own writer) with a message when that cannot be opened. Returns the file written.
std::string OpenVideo(const std::string& stem, double fps, const cv::Size& size, cv::VideoWriter* writer,
                      std::ostream& err) {
  const std::string mp4 = stem + ".mp4", avi = stem + ".avi";
  if (writer->open(mp4, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps, size)) return mp4;
  err << "tcap render: cannot write " << mp4 << " (no FFmpeg MPEG-4 writer); writing " << avi << " (MJPG) instead\n";
  if (writer->open(avi, cv::CAP_OPENCV_MJPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, size)) return avi;
  throw RenderError("cannot write " + avi + " either: check that the folder is writable");
}

/// Camera `name` made safe as a file name (anything but letters, digits, '-', '_', '.'
/// becomes '_'), "camera_" before it where it would be the mosaic's.
std::string FileStem(const std::string& name) {
  std::string stem = name;
  for (char& c : stem)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
  return stem.empty() || stem == "mosaic" ? "camera_" + stem : stem;
}

/// Opens view `view`'s frames and sizes its overlay; a camera that cannot be read keeps a
/// null source and the reason, its overlay sized from the calibration.
void OpenView(View* view, double scale) {
  const std::string& rule = view->input.size_rule;
  if (rule != "exact" && rule != "crop" && rule != "scale")
    throw RenderError("inputs.json: camera " + view->input.name + ": size_rule must be exact, crop or scale, not '" +
                      rule + "'");
  cv::Size frame(view->camera->width(), view->camera->height());
  if (view->input.kind != "video" && view->input.kind != "images") {
    view->problem = "its input is " + view->input.kind + " '" + view->input.input + "', not a video or image folder";
  } else {
    try {
      view->source = OpenFrameSource(view->input.input);
      frame = view->source->ImageSize();
    } catch (const std::exception& e) {
      view->problem = e.what();
    }
  }
  // "scale": the frames were resized to the calibrated size; otherwise pixels are as they are.
  const bool resize = rule == "scale" && view->source;
  view->fx = scale * (resize ? static_cast<double>(view->camera->width()) / frame.width : 1.0);
  view->fy = scale * (resize ? static_cast<double>(view->camera->height()) / frame.height : 1.0);
  view->size = {EvenPixels(frame.width * view->fx), EvenPixels(frame.height * view->fy)};
}

/// Run frame `run_frame` of `view`, resized to its overlay size; black where there is none.
cv::Mat ReadView(View* view, int run_frame) {
  const auto black = [view] { return cv::Mat(view->size, CV_8UC3, cv::Scalar(0, 0, 0)); };
  if (!view->source) return black();
  const FrameRead read = view->source->Read(run_frame + view->input.offset);
  if (read.status != FrameStatus::kOk) {
    if (view->missing++ == 0) view->first_missing = read.reason;
    return black();
  }
  cv::Mat resized;
  cv::resize(read.image, resized, cv::Size(), view->fx, view->fy, cv::INTER_AREA);
  // Usually the overlay size already (even frame sizes): no second image to fill and copy.
  if (resized.size() == view->size) return resized;
  cv::Mat image = black();
  const cv::Rect common = cv::Rect({0, 0}, resized.size()) & cv::Rect({0, 0}, view->size);
  resized(common).copyTo(image(common));
  return image;
}

/// The skeletons of each frame: RUN/keypoints3d/ when the run has it (the published
/// result), else the recording's Skeletons samples.
class SkeletonFrames {
 public:
  SkeletonFrames(const std::string& run_dir, const RecordingReader& recording)
      : folder_((fs::path(run_dir) / "keypoints3d").string()) {
    if (fs::is_directory(folder_)) return;
    folder_.clear();
    for (RecordedSkeletons& sample : recording.Skeletons()) recorded_[sample.frame_id] = std::move(sample.people);
  }
  std::string Source() const { return folder_.empty() ? "run.tcaprec" : folder_; }
  std::vector<Skeleton3D> Of(int frame) const {
    if (folder_.empty()) {
      const auto it = recorded_.find(frame);
      return it == recorded_.end() ? std::vector<Skeleton3D>{} : it->second;
    }
    const std::string path = (fs::path(folder_) / Keypoints3DFileName(frame)).string();
    return fs::exists(path) ? ReadKeypoints3D(path) : std::vector<Skeleton3D>{};
  }

 private:
  std::string folder_;
  std::map<std::int64_t, std::vector<Skeleton3D>> recorded_;
};

/// The layout of skeletons with `joints` joints: the recording's when it matches, else
/// BODY_25 or COCO-17 by count; nullptr (joints only) otherwise.
const SkeletonLayout* LayoutFor(int joints, const SkeletonLayout& recorded) {
  if (recorded.joint_count() == joints) return &recorded;
  for (const SkeletonLayout* layout : {&Body25Layout(), &Coco17Layout(), &Shelf15Layout()})
    if (layout->joint_count() == joints) return layout;
  return nullptr;
}

/// Everything the run holds for one frame, ready to draw.
FrameOverlay LoadFrame(const std::string& run_dir, int frame, const RecordingReader& recording,
                       const SkeletonFrames& skeletons, const RenderArgs& args) {
  FrameOverlay overlay;
  overlay.people = skeletons.Of(frame);
  if (!overlay.people.empty()) overlay.layout = LayoutFor(static_cast<int>(overlay.people[0].joints.cols()), recording.layout());
  overlay.parts = recording.PartsOfFrame(frame);
  if (args.detections) overlay.detections = recording.DetectionsOfFrame(frame);
  const std::string smpl = SmplFramePath(run_dir, frame);
  if (args.mesh != "off" && fs::exists(smpl)) {
    const BodyModel& model = BuiltinBodyModel();
    overlay.meshes = PoseOverlayMeshes(model, ReadSmplFrame(smpl));
    overlay.mesh_faces = &model.data().faces;
    overlay.mesh_closed = model.data().closed_mesh;
  }
  return overlay;
}

std::vector<View> OpenViews(const RunManifest& manifest, const RecordingReader& recording, double scale,
                            std::ostream& err) {
  const std::vector<Camera>& cameras = recording.cameras();
  if (manifest.cameras.size() != cameras.size())
    throw RenderError("inputs.json lists " + std::to_string(manifest.cameras.size()) + " cameras, run.tcaprec's rig " +
                      std::to_string(cameras.size()) + ": they are not from the same run");
  std::vector<View> views(cameras.size());
  int readable = 0;
  for (size_t c = 0; c < cameras.size(); ++c) {
    if (manifest.cameras[c].name != cameras[c].name())
      throw RenderError("inputs.json's camera " + std::to_string(c) + " is '" + manifest.cameras[c].name +
                        "', run.tcaprec's is '" + cameras[c].name() + "': they are not from the same run");
    views[c].camera = &cameras[c];
    views[c].input = manifest.cameras[c];
    OpenView(&views[c], scale);
    if (views[c].source) ++readable;
    else err << "tcap render: camera " << cameras[c].name() << ": cannot read its frames (" << views[c].problem
             << "); rendering the other cameras\n";
  }
  if (readable == 0) throw RenderError("no camera's frames can be read (see above)");
  return views;
}

/// Checks the arguments and that the run folder holds a run; returns the output folder.
std::string CheckInputs(const RenderArgs& args, OverlayOptions* options) {
  const std::optional<MeshStyle> mesh = ParseMeshStyle(args.mesh);
  if (!mesh) throw RenderError("--mesh must be wire, shade or off, not '" + args.mesh + "'");
  if (args.sheet_frames < 0) throw RenderError("--sheet-frames must be >= 0");
  options->scale = args.scale;
  options->mesh = *mesh;
  options->draw_detections = args.detections;
  try {
    options->Validate();
  } catch (const std::invalid_argument& e) {
    throw RenderError(std::string("--scale: ") + e.what());
  }
  for (const std::string& file : {RunManifestPath(args.run_dir), (fs::path(args.run_dir) / "run.tcaprec").string()})
    if (!fs::exists(file))
      throw RenderError(file + " not found: give a run folder written by tcap process or tcap cluster");
  const std::string out_dir = args.out_dir.empty() ? (fs::path(args.run_dir) / "render").string() : args.out_dir;
  fs::create_directories(out_dir);
  return out_dir;
}

/// One render of a run: opens its inputs and outputs, then draws frame after frame.
class RunRenderer {
 public:
  RunRenderer(const RenderArgs& args, std::ostream& out, std::ostream& err)
      : args_(args), out_(out), err_(err), out_dir_(CheckInputs(args, &options_)),
        manifest_(ReadRunManifest(RunManifestPath(args.run_dir))),
        recording_((fs::path(args.run_dir) / "run.tcaprec").string()) {
    for (const std::string& warning : recording_.warnings()) err << "tcap render: " << warning << "\n";
    if (!recording_.has_header()) throw RenderError(recording_.path() + " holds no rig (cut before its header)");
    if (manifest_.frames <= 0) throw RenderError(RunManifestPath(args.run_dir) + ": the run has no frames");
    views_ = OpenViews(manifest_, recording_, args.scale, err);
    skeletons_.emplace(args.run_dir, recording_);
    if (args.mesh != "off" && !fs::is_directory(fs::path(args.run_dir) / "smpl"))
      out << "tcap render: " << args.run_dir << " has no smpl/ folder: no meshes to draw\n";
    fps_ = manifest_.fps;
    if (!(fps_ > 0)) {
      fps_ = kFallbackFps;
      err << "tcap render: inputs.json does not know the frame rate; the videos play at " << fps_ << " fps\n";
    }
    OpenOutputs();
  }

  void Run() {
    const std::vector<int> picked = SheetFrames(manifest_.frames, args_.sheet_frames);
    const std::set<int> sheet_frames(picked.begin(), picked.end());
    ProgressBar bar("render", manifest_.frames);
    for (int i = 0; i < manifest_.frames; ++i) {
      const int frame = manifest_.first_frame + i;
      cv::Mat mosaic = RenderFrame(frame);
      if (sheet_frames.count(i)) sheet_.push_back(mosaic);  // its frame number is on it
      bar.Update(i + 1);
    }
    bar.Finish();
    Finish();
  }

 private:
  void OpenOutputs() {
    cv::Size largest(0, 0);
    for (View& view : views_) {
      largest = {std::max(largest.width, view.size.width), std::max(largest.height, view.size.height)};
      names_.push_back(view.source ? view.camera->name() : view.camera->name() + ": no frames");
      if (args_.per_camera && view.source)
        written_.push_back(OpenVideo((fs::path(out_dir_) / FileStem(view.camera->name())).string(), fps_, view.size,
                                     &view.writer, err_));
    }
    // Lines a little under 1/400 of the picture's height: 2 px on a 960-pixel-high overlay.
    options_.line_width = std::clamp(static_cast<int>(std::lround(largest.height / 480.0)), 1, 20);
    grid_ = FitTileGrid(static_cast<int>(views_.size()), largest, kMosaicBounds);
    written_.push_back(OpenVideo((fs::path(out_dir_) / "mosaic").string(), fps_, grid_.Size(), &mosaic_writer_, err_));
  }

  /// Draws and writes run frame `frame` of every camera and the mosaic; returns the mosaic.
  cv::Mat RenderFrame(int frame) {
    const FrameOverlay overlay = LoadFrame(args_.run_dir, frame, recording_, *skeletons_, args_);
    std::vector<cv::Mat> tiles;
    for (size_t c = 0; c < views_.size(); ++c) {
      cv::Mat image = ReadView(&views_[c], frame);
      if (views_[c].source) DrawFrameOverlay(*views_[c].camera, static_cast<int>(c), overlay, options_, &image);
      if (views_[c].writer.isOpened()) views_[c].writer.write(image);
      tiles.push_back(std::move(image));
    }
    cv::Mat mosaic = TileImages(tiles, names_, grid_);
    DrawCaption("frame " + std::to_string(frame), true, &mosaic);
    mosaic_writer_.write(mosaic);
    return mosaic;
  }

  void Finish() {
    for (View& view : views_) {
      view.writer.release();
      if (view.missing > 0)
        err_ << "tcap render: camera " << view.camera->name() << ": " << view.missing << " of " << manifest_.frames
             << " frames could not be read and are black (first: " << view.first_missing << ")\n";
    }
    mosaic_writer_.release();
    if (!sheet_.empty()) {
      written_.push_back((fs::path(out_dir_) / "contact_sheet.png").string());
      const TileGrid grid = FitTileGrid(static_cast<int>(sheet_.size()), sheet_.front().size(), kSheetBounds);
      if (!cv::imwrite(written_.back(), TileImages(sheet_, {}, grid)))
        throw RenderError("cannot write " + written_.back());
    }
    out_ << "tcap render: " << manifest_.frames << " frames of " << views_.size() << " cameras at " << fps_
         << " fps, skeletons from " << skeletons_->Source() << ", meshes " << args_.mesh << "\n";
    for (const std::string& file : written_) out_ << "  " << file << "\n";
  }

  const RenderArgs& args_;
  std::ostream &out_, &err_;
  OverlayOptions options_;
  std::string out_dir_;
  RunManifest manifest_;
  RecordingReader recording_;
  std::vector<View> views_;
  std::optional<SkeletonFrames> skeletons_;
  double fps_ = kFallbackFps;
  std::vector<std::string> names_, written_;
  TileGrid grid_;
  cv::VideoWriter mosaic_writer_;
  std::vector<cv::Mat> sheet_;
};

}  // namespace

int RunRender(const RenderArgs& args, std::ostream& out, std::ostream& err) {
  try {
    RunRenderer(args, out, err).Run();
    return 0;
  } catch (const RenderError& e) {
    err << "tcap render: " << e.what() << "\n";
  } catch (const IoError& e) {
    err << "tcap render: " << e.what() << "\n";
  } catch (const fs::filesystem_error& e) {
    err << "tcap render: " << e.what() << "\n";
  } catch (const std::exception& e) {  // not the input's fault: say so, with a different code
    err << "tcap render: internal error: " << e.what() << "\n";
    return 1;
  }
  return 2;
}

void AddRenderCommand(CLI::App& app, CommandAction* action) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand(
      "render", "Overlay videos of a run (skeletons, hands, faces, fitted meshes), a mosaic and a contact sheet");
  cmd->add_option("RUN", args->run_dir, "Run folder (inputs.json, run.tcaprec, keypoints3d/, smpl/)")->required();
  cmd->add_option("--out", args->out_dir, "Output folder (default RUN/render)");
  cmd->add_option("--scale", args->scale, "Overlay pixels per camera pixel")
      ->check(CLI::Range(0.05, 4.0))->capture_default_str();
  cmd->add_option("--mesh", args->mesh, "Fitted meshes: shade, wire or off")
      ->check(CLI::IsMember({"shade", "wire", "off"}))->capture_default_str();
  cmd->add_option("--sheet-frames", args->sheet_frames, "Frames on the contact sheet (0: none)")
      ->check(CLI::Range(0, 100))->capture_default_str();
  cmd->add_flag("!--no-per-camera", args->per_camera, "Write only the mosaic, not one video per camera");
  cmd->add_flag("--detections", args->detections, "Also draw the recorded 2D body candidates");
  cmd->callback([args, action] { *action = [args] { return RunRender(*args, std::cout, std::cerr); }; });
}

}  // namespace tcap

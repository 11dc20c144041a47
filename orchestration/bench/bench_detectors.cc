#include "orchestration/bench/bench_detectors.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "fusion/quality/sample_statistics.h"

namespace tcap {
namespace {

namespace fs = std::filesystem;

// Two women of samples.jpg's group photo, head to feet. Their hands are partly hidden (a
// glass, a bag), so fewer than 4 hands may be reported, but every wrist and head is
// confident: all 4 hand RoIs run the palm detector and the hand network, 2 head RoIs dlib.
const cv::Rect kTwoPeople(230, 420, 330, 738);

}  // namespace

cv::Mat TwoPersonCrop(const std::string& assets) {
  const fs::path path = fs::path(assets) / "samples.jpg";
  const cv::Mat image = cv::imread(path.string());
  if (image.empty()) throw std::runtime_error(path.string() + " not found: run scripts/fetch_models.sh");
  return image(kTwoPeople).clone();
}

DetectorBenchRow BenchDetectorConfig(const cv::Mat& image, const ImageDetectorOptions& options, int threads,
                                     int repeats) {
  const int previous_threads = cv::getNumThreads();
  cv::setNumThreads(threads);
  DetectorBenchRow row;
  row.body = options.body;
  row.hands = options.hand.hands;
  row.threads = threads;
  ImageDetector detector(options);
  detector.Detect(image);  // warm-up: first-run allocations of OpenCV DNN
  std::vector<double> body, palm, landmarks, fit, face, total;
  for (int r = 0; r < repeats; ++r) {
    const ImageDetections found = detector.Detect(image);
    const DetectorTimings& t = found.timings;
    body.push_back(t.body_ms);
    palm.push_back(t.palm_ms);
    landmarks.push_back(t.hand_landmark_ms);
    fit.push_back(t.hand_fit_ms);
    face.push_back(t.face_ms);
    total.push_back(t.total_ms);
    row.palm_passes += static_cast<double>(t.palm_passes) / repeats;
    row.hand_passes += static_cast<double>(t.hand_passes) / repeats;
    row.people = static_cast<int>(found.people.size());
    row.hands_found = row.faces_found = 0;
    for (const ImagePerson& p : found.people) {
      row.hands_found += static_cast<int>(p.hands.size());
      row.faces_found += p.face.has_value();
    }
  }
  cv::setNumThreads(previous_threads);
  row.median = {Median(body), Median(palm), Median(landmarks), Median(fit), Median(face), Median(total)};
  // Every vector holds `repeats` (>= 1) timings, a stage that never ran timing 0: no NaN.
  row.mean = {Mean(body), Mean(palm), Mean(landmarks), Mean(fit), Mean(face), Mean(total)};
  return row;
}

namespace {

/// The bench's image: the built-in two-person crop, or --image.
cv::Mat LoadBenchImage(const BenchDetectorsArgs& args) {
  if (args.image.empty()) return TwoPersonCrop(args.assets);
  cv::Mat image = cv::imread(args.image);
  if (image.empty()) throw std::runtime_error("image " + args.image + " not found or not readable");
  return image;
}

/// The image line and the column titles.
void PrintDetectorHeader(const BenchDetectorsArgs& args, const cv::Mat& image, std::ostream& out) {
  out << "tcap bench detectors: " << (args.image.empty() ? "two people of samples.jpg" : args.image) << ", "
      << image.cols << " x " << image.rows << " px, median of " << args.repeats << " runs (ms)\n";
  char line[256];
  std::snprintf(line, sizeof line, "%-5s %-8s %-5s %-7s %3s %6s %5s %5s %5s %5s %7s %7s %7s %7s %7s %7s\n", "mode",
                "body", "hands", "boxes", "thr", "people", "hands", "faces", "palm#", "hand#", "body", "palm", "hand_nn",
                "fit", "face", "total");
  out << line;
}

/// Times one configuration of the detectors on `image` and prints its row: medians of first
/// frames, or means per frame of a video (`video`: hands and faces tracked).
void PrintDetectorRow(const cv::Mat& image, const BenchDetectorsArgs& args, std::ostream& out, bool video,
                      const char* body, const char* hands, bool palm, bool rotation, int threads,
                      const char* palm_model = "handdetect-128") {
  ImageDetectorOptions options;
  options.model_dir = args.models;
  options.body = body;
  options.hand.hands = hands;
  options.hand.palm_detector = palm;
  options.hand.palm_model = palm_model;
  options.hand.rotation_pass = rotation;
  options.hand.track = video;
  options.hand.tracking.search_interval = args.search_interval;
  options.face.hog_search_interval = args.search_interval;
  options.face.track = video;
  const DetectorBenchRow r = BenchDetectorConfig(image, options, threads, args.repeats);
  const DetectorTimings& m = video ? r.mean : r.median;
  const char* boxes = !palm ? (rotation ? "roi" : "roi/1") : std::string(palm_model) == "handdetect" ? "palm256" : "palm";
  char line[256];
  std::snprintf(line, sizeof line,
                "%-5s %-8s %-5s %-7s %3d %6d %5d %5d %5.1f %5.1f %7.1f %7.1f %7.1f %7.1f %7.1f %7.1f\n",
                video ? "video" : "first", body, hands, boxes, threads, r.people, r.hands_found, r.faces_found,
                r.palm_passes, r.hand_passes, m.body_ms, m.palm_ms, m.hand_landmark_ms, m.hand_fit_ms, m.face_ms,
                m.total_ms);
  out << line << std::flush;
}

/// Every configuration's row: first frames and video, each hand network, with and without
/// the palm pass, on 2 and 1 threads; then the larger body input and the 256 palm model.
void PrintDetectorRows(const cv::Mat& image, const BenchDetectorsArgs& args, std::ostream& out) {
  for (const bool video : {false, true}) {
    for (const char* hands : {"lite", "full"}) {
      for (const int threads : {2, 1}) PrintDetectorRow(image, args, out, video, "256", hands, true, true, threads);
    }
    // The fast profile: no palm pass (the wrist RoI is the hand box); roi/1: one hand-network pass.
    for (const char* hands : {"lite", "full"}) {
      PrintDetectorRow(image, args, out, video, "256", hands, false, true, 2);
      if (!video) PrintDetectorRow(image, args, out, video, "256", hands, false, false, 2);
    }
  }
  for (const char* hands : {"lite", "full"}) PrintDetectorRow(image, args, out, false, "384x640", hands, true, true, 2);
  PrintDetectorRow(image, args, out, false, "256", "lite", true, true, 2, "handdetect");
}

}  // namespace

int RunBenchDetectors(const BenchDetectorsArgs& args, std::ostream& out, std::ostream& err) {
  try {
    if (args.repeats < 1) throw std::invalid_argument("--repeats must be >= 1");
    if (args.search_interval < 1) throw std::invalid_argument("--search-interval must be >= 1");
    const cv::Mat image = LoadBenchImage(args);
    PrintDetectorHeader(args, image, out);
    PrintDetectorRows(image, args, out);
    out << "mode: first = every run a first frame (median), video = consecutive frames, hands and faces tracked "
           "(mean per frame; an empty hand RoI is searched every "
        << args.search_interval
        << " frames); boxes: palm = palm detector (128 x 128 grid) in each wrist RoI, palm256 = its 256 x 256 input, roi = the RoI itself, roi/1 = the RoI and one "
           "hand-network pass; palm#, hand#: palm and hand-network forward passes per frame; hand_nn: hand landmark network, every hand box; fit: hand pose fit; face: dlib (HOG "
           "unless tracked) + 68 landmarks; total includes RoIs and NMS\n";
    return 0;
  } catch (const std::exception& e) {
    err << "tcap bench detectors: " << e.what() << "\n";
    return 2;
  }
}

void AddBenchDetectorsCommand(CLI::App& bench, CommandAction* action) {
  auto args = std::make_shared<BenchDetectorsArgs>();
  CLI::App* cmd = bench.add_subcommand(
      "detectors", "Per-view edge latency of the real networks (2 people: body, 4 hands, 2 faces) per network");
  cmd->add_option("--repeats", args->repeats, "Timed runs per configuration (median)")
      ->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--image", args->image, "A photo instead of the built-in two-person crop")->check(CLI::ExistingFile);
  cmd->add_option("--models", args->models, "Model folder")->capture_default_str();
  cmd->add_option("--search-interval", args->search_interval,
                  "Video rows: frames between searches of a hand or head RoI where nothing is tracked")
      ->capture_default_str();
  cmd->callback([action, args] { *action = [args] { return RunBenchDetectors(*args, std::cout, std::cerr); }; });
}

}  // namespace tcap

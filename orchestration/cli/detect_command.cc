#include "orchestration/cli/detect_command.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/skeleton/layout.h"

namespace tcap {
namespace {

namespace fs = std::filesystem;

// Joints below this score are not drawn (MoveNet's people keep every joint, scored).
constexpr double kMinDrawScore = 0.2;

const cv::Scalar kPersonColours[] = {{255, 128, 0}, {0, 200, 0},   {255, 0, 255},
                                     {0, 200, 255}, {255, 255, 0}, {128, 0, 255}};
const cv::Scalar kLeftHand(0, 255, 255), kRightHand(255, 255, 0), kFace(0, 255, 0), kRoi(200, 200, 200),
    kJoint(0, 0, 255);

cv::Point2d Pt(const Eigen::Matrix3Xd& m, int k) { return {m(0, k), m(1, k)}; }

void DrawBox(cv::Mat* img, const PixelBox& b, const cv::Scalar& colour, int thickness) {
  cv::rectangle(*img, cv::Point2d(b.x, b.y), cv::Point2d(b.x + b.width, b.y + b.height), colour, thickness);
}

void DrawHand(cv::Mat* img, const ImageHand& hand, int thickness) {
  const cv::Scalar colour = hand.side == BodyPart::kLeftHand ? kLeftHand : kRightHand;
  DrawBox(img, hand.box, colour, thickness);
  const Eigen::Matrix3Xd& k = hand.keypoints;
  for (int finger = 0; finger < 5; ++finger) {  // OpenPose hand order: wrist, then 4 joints per finger
    int previous = 0;
    for (int j = 1 + 4 * finger; j <= 4 + 4 * finger; previous = j++)
      if (k(2, previous) > 0 && k(2, j) > 0) cv::line(*img, Pt(k, previous), Pt(k, j), colour, 1, cv::LINE_AA);
  }
  for (int j = 0; j < k.cols(); ++j)
    if (k(2, j) > 0) cv::circle(*img, Pt(k, j), std::max(1, thickness), kJoint, cv::FILLED, cv::LINE_AA);
}

nlohmann::json BoxJson(const PixelBox& b) { return {b.x, b.y, b.width, b.height}; }
nlohmann::json PointsJson(const Eigen::Matrix3Xd& m) {
  nlohmann::json a = nlohmann::json::array();
  for (int k = 0; k < m.cols(); ++k) a.push_back({m(0, k), m(1, k), m(2, k)});
  return a;
}
template <typename V>
nlohmann::json VectorJson(const V& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

}  // namespace

cv::Mat DrawDetections(const cv::Mat& image, const ImageDetections& found) {
  cv::Mat img;
  if (image.channels() == 1) cv::cvtColor(image, img, cv::COLOR_GRAY2BGR);
  else img = image.clone();
  // Lines scale with the image so that a 4K overlay stays legible.
  const int thickness = std::max(1, static_cast<int>(std::lround(std::max(img.cols, img.rows) / 640.0)));
  for (size_t i = 0; i < found.people.size(); ++i) {
    const ImagePerson& p = found.people[i];
    const cv::Scalar colour = kPersonColours[i % 6];
    const Eigen::Matrix3Xd& k = p.body.keypoints;
    for (const std::optional<PixelBox>& roi : p.hand_rois)
      if (roi) DrawBox(&img, *roi, kRoi, 1);
    if (p.head_roi) DrawBox(&img, *p.head_roi, kRoi, 1);
    for (const auto& [a, b] : Coco17Layout().limbs)
      if (k(2, a) >= kMinDrawScore && k(2, b) >= kMinDrawScore)
        cv::line(img, Pt(k, a), Pt(k, b), colour, 2 * thickness, cv::LINE_AA);
    for (int j = 0; j < 17; ++j)
      if (k(2, j) >= kMinDrawScore) cv::circle(img, Pt(k, j), 2 * thickness, kJoint, cv::FILLED, cv::LINE_AA);
    for (const ImageHand& hand : p.hands) DrawHand(&img, hand, thickness);
    if (p.face) {
      DrawBox(&img, p.face->box, kFace, thickness);
      for (int j = 0; j < p.face->landmarks.cols(); ++j)
        if (p.face->landmarks(2, j) > 0) cv::circle(img, Pt(p.face->landmarks, j), thickness, kFace, cv::FILLED);
    }
    cv::putText(img, std::to_string(i), cv::Point2d(p.body.box(0), p.body.box(1) - 4), cv::FONT_HERSHEY_SIMPLEX,
                0.5 * thickness, colour, thickness);
  }
  return img;
}

nlohmann::json DetectionsJson(const ImageDetections& found) {
  nlohmann::json people = nlohmann::json::array();
  for (const ImagePerson& p : found.people) {
    nlohmann::json person{{"score", p.body.score},
                          {"box", {p.body.box(0), p.body.box(1), p.body.box(2) - p.body.box(0), p.body.box(3) - p.body.box(1)}},
                          {"keypoints", PointsJson(p.body.keypoints)}};
    for (int s = 0; s < 2; ++s)
      person["hand_rois"].push_back(p.hand_rois[s] ? BoxJson(*p.hand_rois[s]) : nlohmann::json());
    person["head_roi"] = p.head_roi ? BoxJson(*p.head_roi) : nlohmann::json();
    person["hands"] = nlohmann::json::array();
    for (const ImageHand& h : p.hands)
      person["hands"].push_back({{"side", std::string(BodyPartName(h.side))},
                                 {"box", BoxJson(h.box)},
                                 {"palm_score", h.palm_score},
                                 {"hand_score", h.hand_score},
                                 {"right_hand_probability", h.right_hand_probability},
                                 {"keypoints", PointsJson(h.keypoints)},
                                 {"pose", VectorJson(h.regression.pose)},
                                 {"orientation", VectorJson(h.regression.orientation)}});
    person["face"] =
        p.face ? nlohmann::json{{"box", BoxJson(p.face->box)}, {"landmarks", PointsJson(p.face->landmarks)}}
               : nlohmann::json();
    people.push_back(std::move(person));
  }
  const DetectorTimings& t = found.timings;
  return {{"people", people},
          {"timings_ms",
           {{"body", t.body_ms}, {"palm", t.palm_ms}, {"hand_landmarks", t.hand_landmark_ms},
            {"hand_fit", t.hand_fit_ms}, {"face", t.face_ms}, {"total", t.total_ms}}}};
}

std::string PersonSummary(int i, const ImagePerson& p) {
  int joints = 0;
  for (int j = 0; j < 17; ++j) joints += p.body.keypoints(2, j) >= kMinDrawScore;
  char line[512];
  int n = std::snprintf(line, sizeof line, "person %d: score %.2f, box (%.0f, %.0f)-(%.0f, %.0f), %2d/17 joints;", i,
                        p.body.score, p.body.box(0), p.body.box(1), p.body.box(2), p.body.box(3), joints);
  for (const ImageHand& h : p.hands)
    n += std::snprintf(line + n, sizeof line - n, " %s hand %.0fx%.0f px (palm %.2f, presence %.2f, right %.2f);",
                       h.side == BodyPart::kLeftHand ? "left" : "right", h.box.width, h.box.height, h.palm_score,
                       h.hand_score, h.right_hand_probability);
  if (p.hands.empty()) n += std::snprintf(line + n, sizeof line - n, " no hands;");
  if (p.face)
    std::snprintf(line + n, sizeof line - n, " face %.0fx%.0f px, 68 landmarks (confidence %.1f)", p.face->box.width,
                  p.face->box.height, p.face->landmarks.row(2).maxCoeff());
  else
    std::snprintf(line + n, sizeof line - n, p.head_roi ? " no face in the head RoI" : " no head RoI");
  return line;
}

std::string TimingsSummary(const DetectorTimings& t) {
  char line[256];
  std::snprintf(line, sizeof line,
                "ms: body %.1f, palm %.1f, hand landmarks %.1f, hand fit %.1f, face %.1f, total %.1f", t.body_ms,
                t.palm_ms, t.hand_landmark_ms, t.hand_fit_ms, t.face_ms, t.total_ms);
  return line;
}

int RunDetect(const DetectArgs& args, std::ostream& out, std::ostream& err) {
  try {
    if (!fs::is_regular_file(args.image)) {
      err << "tcap detect: image " << args.image << " not found\n";
      return 2;
    }
    const cv::Mat image = cv::imread(args.image, cv::IMREAD_COLOR);
    if (image.empty()) {
      err << "tcap detect: " << args.image << " is not an image OpenCV can read (JPEG, PNG, ...)\n";
      return 2;
    }
    ImageDetectorOptions options;
    options.model_dir = args.models;
    options.body = args.body;
    options.hand.hands = args.hands;
    options.hand.rotation_pass = args.rotation_pass;
    options.hand.palm_detector = args.palm_detector;
    options.hand.track = false;  // one image
    options.faces = args.faces;
    ImageDetector detector(options);
    const ImageDetections found = detector.Detect(image);

    out << args.image << ": " << image.cols << " x " << image.rows << ", " << found.people.size() << " people\n";
    for (size_t i = 0; i < found.people.size(); ++i) out << PersonSummary(static_cast<int>(i), found.people[i]) << "\n";
    out << TimingsSummary(found.timings) << "\n";

    if (!cv::imwrite(args.out, DrawDetections(image, found))) {
      err << "tcap detect: cannot write the overlay " << args.out << "\n";
      return 2;
    }
    out << "overlay: " << args.out << "\n";
    if (!args.json.empty()) {
      std::ofstream json(args.json);
      if (!(json << DetectionsJson(found).dump(1) << "\n")) {
        err << "tcap detect: cannot write " << args.json << "\n";
        return 2;
      }
      out << "json: " << args.json << "\n";
    }
    return 0;
  } catch (const std::exception& e) {
    err << "tcap detect: " << e.what() << "\n";
    return 2;
  }
}

void AddDetectCommand(CLI::App& app, CommandAction* action) {
  auto args = std::make_shared<DetectArgs>();
  CLI::App* cmd = app.add_subcommand("detect", "Run the edge networks on one image and draw what they find");
  cmd->add_option("IMAGE", args->image, "The photo")->required();
  cmd->add_option("--out", args->out, "Overlay PNG to write")->required();
  cmd->add_option("--models", args->models, "Model folder (tcap models import)")->capture_default_str();
  cmd->add_option("--body", args->body, "MoveNet input")->check(CLI::IsMember({"256", "384x640"}))->capture_default_str();
  cmd->add_option("--hands", args->hands, "Hand landmark network")->check(CLI::IsMember({"full", "lite"}))
      ->capture_default_str();
  cmd->add_flag("!--no-rotation", args->rotation_pass, "Skip the hand network's turned second pass");
  cmd->add_flag("!--no-palm", args->palm_detector, "Use the wrist RoIs as hand boxes (no palm detector)");
  cmd->add_flag("!--no-faces", args->faces, "Skip the dlib face backend");
  cmd->add_option("--json", args->json, "Also write the detections as JSON");
  cmd->callback([action, args] { *action = [args] { return RunDetect(*args, std::cout, std::cerr); }; });
}

}  // namespace tcap

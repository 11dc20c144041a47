#include "fusion/output/overlay_drawing.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cctype>
#include <optional>
#include <stdexcept>
#include <string>

namespace tcap {
namespace {

// iBUG 300-W landmark chains: first, last index and whether the chain closes.
struct Chain {
  int first, last;
  bool closed;
};
constexpr Chain kFaceChains[] = {
    {0, 16, false},  {17, 21, false}, {22, 26, false}, {27, 30, false}, {31, 35, false},
    {36, 41, true},  {42, 47, true},  {48, 59, true},  {60, 67, true},
};
// How much lighter than the body a person's hands and face are drawn.
constexpr double kPartTint = 0.45;
// Distance (m) from the eyes, ears or nose to the top of the head, about: the id label
// goes that far above the highest of them.
constexpr double kHeadRadius = 0.12;

/// Whether a layout's joint is on the head (nose, eyes, ears, "TopHead"...), by name.
bool IsHeadJointName(std::string name) {
  for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* part : {"nose", "eye", "ear", "head"})
    if (name.find(part) != std::string::npos) return true;
  return false;
}

std::optional<cv::Point2d> Projected(const Camera& camera, const Eigen::Vector3d& world, double scale,
                                     const cv::Size& size) {
  Eigen::Vector2d pixel;
  if (!camera.Project(world, &pixel)) return std::nullopt;
  const cv::Point2d p = OverlayPixel(pixel, scale);
  if (!Drawable(p, size)) return std::nullopt;
  return p;
}

std::optional<cv::Point2d> Keypoint(const Eigen::Matrix3Xd& keypoints, int k, double scale, const cv::Size& size) {
  if (!(keypoints(2, k) > 0)) return std::nullopt;
  const cv::Point2d p = OverlayPixel(keypoints.col(k).head<2>(), scale);
  if (!Drawable(p, size)) return std::nullopt;
  return p;
}

/// Text with a dark outline, readable on any background; `anchor` is its bottom centre.
void Label(const std::string& text, const cv::Point2d& anchor, const cv::Scalar& colour, int line_width,
           cv::Mat* image) {
  const double font_scale = 0.35 * line_width + 0.2;
  const int thickness = std::max(1, line_width / 2 + 1);
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, font_scale, thickness, &baseline);
  const cv::Point origin(static_cast<int>(anchor.x - size.width / 2.0), static_cast<int>(anchor.y));
  cv::putText(*image, text, origin, cv::FONT_HERSHEY_SIMPLEX, font_scale, {0, 0, 0}, thickness + 2, cv::LINE_AA);
  cv::putText(*image, text, origin, cv::FONT_HERSHEY_SIMPLEX, font_scale, colour, thickness, cv::LINE_AA);
}

void Polyline(const Eigen::Matrix3Xd& keypoints, const std::vector<int>& chain, bool closed, const cv::Scalar& colour,
              int width, double scale, cv::Mat* image) {
  const size_t n = chain.size();
  for (size_t i = 0; i + (closed ? 0 : 1) < n; ++i) {
    const auto a = Keypoint(keypoints, chain[i], scale, image->size());
    const auto b = Keypoint(keypoints, chain[(i + 1) % n], scale, image->size());
    if (a && b) cv::line(*image, *a, *b, colour, width, cv::LINE_AA);
  }
}

/// Where the id of `person` goes: above the top of the head (the highest projected head
/// joint, raised by the head's projected radius), or above the highest joint when no head
/// joint is seen.
std::optional<cv::Point2d> LabelAnchor(const Camera& camera, const Skeleton3D& person, const SkeletonLayout* layout,
                                       const std::vector<std::optional<cv::Point2d>>& points,
                                       const OverlayOptions& options) {
  const bool named = layout != nullptr && layout->joint_count() == static_cast<int>(points.size());
  std::optional<int> head, top;
  for (int j = 0; j < static_cast<int>(points.size()); ++j) {
    if (!points[j]) continue;
    if (!top || points[j]->y < points[*top]->y) top = j;
    if (named && IsHeadJointName(layout->joint_names[j]) && (!head || points[j]->y < points[*head]->y)) head = j;
  }
  const double gap = 4.0 * options.line_width + 4.0;
  if (!head) return top ? std::optional<cv::Point2d>(cv::Point2d(points[*top]->x, points[*top]->y - gap)) : std::nullopt;
  const double depth = camera.Depth(person.joints.col(*head).head<3>());
  const double radius = options.scale * camera.K()(1, 1) * kHeadRadius / depth;
  return cv::Point2d(points[*head]->x, points[*head]->y - radius - options.line_width - 2.0);
}

void RequireBgr(const cv::Mat* image, const char* who) {
  if (image == nullptr || image->type() != CV_8UC3)
    throw std::invalid_argument(std::string(who) + ": the image must be 8-bit BGR");
}

}  // namespace

void DrawSkeleton(const Camera& camera, const Skeleton3D& person, const SkeletonLayout* layout,
                  const OverlayOptions& options, cv::Mat* image) {
  RequireBgr(image, "DrawSkeleton");
  const int joints = static_cast<int>(person.joints.cols());
  std::vector<std::optional<cv::Point2d>> points(joints);
  for (int j = 0; j < joints; ++j)
    if (person.joints(3, j) > 0) points[j] = Projected(camera, person.joints.col(j).head<3>(), options.scale, image->size());
  const cv::Scalar colour = TrackColour(person.id);
  const int width = options.line_width;
  if (layout != nullptr && layout->joint_count() == joints)
    for (int j = 0; j < joints; ++j) {
      const int parent = layout->parents[j];
      if (parent >= 0 && points[j] && points[parent]) cv::line(*image, *points[j], *points[parent], colour, width, cv::LINE_AA);
    }
  // Dark rims first, then the dots: close joints (a face seen from afar) keep their colour.
  for (const auto& p : points)
    if (p) cv::circle(*image, *p, width + 2, {0, 0, 0}, cv::FILLED, cv::LINE_AA);
  for (const auto& p : points)
    if (p) cv::circle(*image, *p, width + 1, colour, cv::FILLED, cv::LINE_AA);
  if (const std::optional<cv::Point2d> anchor = LabelAnchor(camera, person, layout, points, options))
    Label(std::to_string(person.id), *anchor, colour, width, image);
}

void DrawPart(const PartObservation& part, const OverlayOptions& options, cv::Mat* image) {
  RequireBgr(image, "DrawPart");
  if (part.keypoints.cols() != BodyPartKeypointCount(part.part))
    throw std::invalid_argument("DrawPart: a " + std::string(BodyPartName(part.part)) + " has " +
                                std::to_string(BodyPartKeypointCount(part.part)) + " keypoints, got " +
                                std::to_string(part.keypoints.cols()));
  const cv::Scalar colour = Tint(TrackColour(part.person_id), kPartTint);
  const int width = std::max(1, options.line_width / 2);
  if (part.part == BodyPart::kFace) {
    for (const Chain& c : kFaceChains) {
      std::vector<int> chain;
      for (int k = c.first; k <= c.last; ++k) chain.push_back(k);
      Polyline(part.keypoints, chain, c.closed, colour, width, options.scale, image);
    }
  } else {
    for (int finger = 0; finger < 5; ++finger)  // OpenPose hand order: wrist, then 4 joints per finger
      Polyline(part.keypoints, {0, 1 + 4 * finger, 2 + 4 * finger, 3 + 4 * finger, 4 + 4 * finger}, false, colour,
               width, options.scale, image);
  }
  // Face landmarks are dense: smaller dots than the hand joints.
  const int radius = part.part == BodyPart::kFace ? width : width + 1;
  for (int k = 0; k < part.keypoints.cols(); ++k)
    if (const auto p = Keypoint(part.keypoints, k, options.scale, image->size()))
      cv::circle(*image, *p, radius, colour, cv::FILLED, cv::LINE_AA);
}

void DrawDetections(const ViewDetections& detections, const OverlayOptions& options, cv::Mat* image) {
  RequireBgr(image, "DrawDetections");
  for (const std::vector<JointCandidate>& joint : detections.candidates)
    for (const JointCandidate& candidate : joint) {
      const cv::Point2d p = OverlayPixel(candidate.pixel, options.scale);
      if (candidate.score > 0 && Drawable(p, image->size()))
        cv::circle(*image, p, std::max(1, options.line_width / 2), {200, 200, 200}, cv::FILLED, cv::LINE_AA);
    }
}

void DrawFrameOverlay(const Camera& camera, int view, const FrameOverlay& frame, const OverlayOptions& options,
                      cv::Mat* image) {
  options.Validate();
  RequireBgr(image, "DrawFrameOverlay");
  if (!frame.meshes.empty()) {
    if (frame.mesh_faces == nullptr) throw std::invalid_argument("DrawFrameOverlay: meshes without mesh_faces");
    DrawMeshes(camera, frame.meshes, *frame.mesh_faces, frame.mesh_closed, options, image);
  }
  const size_t v = static_cast<size_t>(view);
  if (options.draw_detections && view >= 0 && v < frame.detections.size())
    DrawDetections(frame.detections[v], options, image);
  for (const Skeleton3D& person : frame.people) DrawSkeleton(camera, person, frame.layout, options, image);
  if (view >= 0 && v < frame.parts.size())
    for (const PartObservation& part : frame.parts[v]) DrawPart(part, options, image);
}

}  // namespace tcap

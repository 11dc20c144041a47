#include "edge/bootstrap/part_bootstrapper.h"

#include <chrono>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>

#include "edge/bootstrap/part_scores.h"
#include "edge/bootstrap/regressed_hand.h"
#include "edge/bootstrap/double_check_nms.h"
#include "common/metrics/stopwatch.h"

namespace tcap {
namespace {

using Clock = std::chrono::steady_clock;


constexpr int kNoseLandmark = 30;  // iBUG nose tip

// Backends called on the same crop twice (two RoIs catching the same hand) answer once.
struct CropKey {
  double x, y, w, h;
  int side;
  bool operator<(const CropKey& o) const { return std::tie(x, y, w, h, side) < std::tie(o.x, o.y, o.w, o.h, o.side); }
};

/// Sums the time spent inside the backends (the networks), apart from the bootstrapping's own.
struct BackendTimer {
  double ms = 0;
  /// `call()`'s result; its duration is added to `ms`.
  template <typename Call>
  auto operator()(Call&& call) {
    const auto t0 = Clock::now();
    auto result = call();
    ms += MillisecondsSince(t0);
    return result;
  }
};

/// The proposals of one view: every RoI_alpha's face or scored hand boxes, with the hand
/// backends' answers kept per crop (see CropKey) and their time summed.
class ViewProposals {
 public:
  ViewProposals(const BodyModel& model, const BootstrapOptions& options, const Camera& camera, const ViewFrame& frame,
                const PartBackends& backends)
      : model_(model), options_(options), camera_(camera), frame_(frame), backends_(backends) {}

  /// Adds the proposals of `roi`: its face, or its hand's boxes.
  void Add(const RoiAlpha& roi) {
    if (roi.part == BodyPart::kFace) {
      AddFace(roi);
    } else {
      AddHand(roi);
    }
  }

  /// The proposals added so far, in RoI order.
  std::vector<PartObservation>& proposals() { return proposals_; }
  /// The time spent inside the backends so far.
  double backend_ms() const { return timed_.ms; }

 private:
  /// The face backend's landmarks in `roi`, scored against the skeleton's nose.
  void AddFace(const RoiAlpha& roi) {
    const std::optional<FaceDetection> face = timed_([&] { return backends_.faces->Detect(frame_, roi.box); });
    if (!face) return;
    if (face->landmarks.rows() != 3 || face->landmarks.cols() != 68) {
      throw std::invalid_argument("PartBootstrapper: the face backend returned " +
                                  std::to_string(face->landmarks.cols()) + " landmarks, expected 68");
    }
    PartObservation o;
    o.view = frame_.view;
    o.person_id = roi.person_id;
    o.part = BodyPart::kFace;
    o.box = face->box;
    o.keypoints = face->landmarks;
    o.zeta = 1.0;  // one modality
    const double diag = std::max(1.0, o.box.Diagonal());
    o.xi = o.keypoints(2, kNoseLandmark) > 0 && roi.body_anchor.x() > -1e8
               ? CrossScaleScore(roi.body_anchor, o.keypoints.col(kNoseLandmark).head<2>(), diag)
               : 0.0;
    proposals_.push_back(std::move(o));
  }

  /// Every RoI_beta of `roi` with its keypoints and regression, scored (zeta, xi); a fallback
  /// box (the RoI itself) only when it scores fallback_min_score.
  void AddHand(const RoiAlpha& roi) {
    bool fallback = false;
    std::vector<DetectedBox> boxes = HandBoxes(roi, &fallback);
    TurnAlongForearm(roi, &boxes);
    for (const DetectedBox& box : boxes) {
      if (!(box.box.width > 0 && box.box.height > 0)) continue;
      const Eigen::Matrix3Xd& keypoints = Keypoints(box);
      const HandRegression& regression = Regression(box, roi.part);
      PartObservation o;
      o.view = frame_.view;
      o.person_id = roi.person_id;
      o.part = roi.part;
      o.box = box.box;
      o.keypoints = keypoints;
      o.regressed_pose = regression.pose;
      o.regressed_orientation = regression.orientation;
      ScoreHandObservation(model_, camera_, roi.wrist_world, roi.body_anchor, &o);
      if (fallback && o.zeta + o.xi < options_.fallback_min_score) continue;
      proposals_.push_back(std::move(o));
    }
  }

  /// The hand boxes (RoI_beta) in `roi`: the RoI itself in the per-wrist baseline, else the
  /// detector's, or the RoI as a fallback (`*fallback`) when the detector searched and found none.
  std::vector<DetectedBox> HandBoxes(const RoiAlpha& roi, bool* fallback) {
    if (options_.mode == BootstrapMode::kPerWristBaseline) return {{roi.box, 1.0, std::nullopt}};
    std::vector<DetectedBox> boxes = timed_([&] { return backends_.hands->Detect(frame_, roi.box); });
    *fallback = boxes.empty() && options_.fallback_to_roi_alpha && backends_.hands->SearchedLastRoi();
    if (*fallback) boxes = {{roi.box, 0.0, std::nullopt}};
    return boxes;
  }

  /// Boxes without a known turn (the RoI itself, a detector without keypoints) get the
  /// forearm's: RoI_alpha's centre lies beyond the 3D wrist along it (Eq. 1).
  void TurnAlongForearm(const RoiAlpha& roi, std::vector<DetectedBox>* boxes) const {
    Eigen::Vector2d wrist;
    if (camera_.Project(roi.wrist_world, &wrist)) {
      for (DetectedBox& box : *boxes)
        if (!box.angle) box.angle = AngleToUpright(roi.centre - wrist);
    }
  }

  /// The hand keypoint backend's 21 keypoints in `box`, once per crop.
  const Eigen::Matrix3Xd& Keypoints(const DetectedBox& box) {
    const CropKey crop{box.box.x, box.box.y, box.box.width, box.box.height, -1};
    auto kp = keypoint_cache_.find(crop);
    if (kp == keypoint_cache_.end()) {
      const auto detect = [&] { return backends_.hand_keypoints->DetectInBox(frame_, box); };
      kp = keypoint_cache_.emplace(crop, timed_(detect)).first;
    }
    const Eigen::Matrix3Xd& keypoints = kp->second;
    if (keypoints.rows() != 3 || keypoints.cols() != 21) {
      throw std::invalid_argument("PartBootstrapper: the hand keypoint backend returned " +
                                  std::to_string(keypoints.cols()) + " keypoints, expected 21");
    }
    return keypoints;
  }

  /// The `side` regressor's answer on `box`, once per crop and side.
  const HandRegression& Regression(const DetectedBox& box, BodyPart side) {
    const CropKey sided{box.box.x, box.box.y, box.box.width, box.box.height, static_cast<int>(side)};
    auto rg = regression_cache_.find(sided);
    if (rg == regression_cache_.end()) {
      const auto regress = [&] { return backends_.hand_regressor->Regress(frame_, box.box, side); };
      rg = regression_cache_.emplace(sided, timed_(regress)).first;
    }
    return rg->second;
  }

  const BodyModel& model_;
  const BootstrapOptions& options_;
  const Camera& camera_;
  const ViewFrame& frame_;
  const PartBackends& backends_;
  BackendTimer timed_;
  std::map<CropKey, Eigen::Matrix3Xd> keypoint_cache_;
  std::map<CropKey, HandRegression> regression_cache_;
  std::vector<PartObservation> proposals_;
};

/// The proposals the double-check NMS keeps among those scoring min_score (all of them in
/// the per-wrist baseline).
std::vector<PartObservation> KeepAfterNms(std::vector<PartObservation> proposals, const BootstrapOptions& options) {
  if (options.mode == BootstrapMode::kPerWristBaseline) return proposals;
  std::vector<PartProposal> candidates;
  std::vector<int> index;
  for (size_t i = 0; i < proposals.size(); ++i) {
    const PartObservation& p = proposals[i];
    if (p.zeta + p.xi < options.min_score) continue;
    candidates.push_back({p.person_id, p.part, p.box, p.zeta + p.xi});
    index.push_back(static_cast<int>(i));
  }
  std::vector<PartObservation> kept;
  for (int k : DoubleCheckNms(candidates, options.nms_iou)) kept.push_back(std::move(proposals[index[k]]));
  return kept;
}

}  // namespace

PartBootstrapper::PartBootstrapper(const BodyModel& hand_model, BootstrapOptions options)
    : model_(hand_model), options_(options) {
  options_.Validate();
  if (hand_model.keypoints().left_hand.size() != 21 || hand_model.keypoints().right_hand.size() != 21) {
    throw std::invalid_argument("PartBootstrapper: model '" + hand_model.name() + "' has no hand keypoints");
  }
}

std::vector<PartObservation> PartBootstrapper::Run(const Camera& camera, const ViewFrame& frame,
                                                   const std::vector<PersonInView>& people, const PartBackends& backends,
                                                   BootstrapStats* stats) const {
  if (!backends.hands || !backends.hand_keypoints || !backends.hand_regressor || !backends.faces) {
    throw std::invalid_argument("PartBootstrapper::Run: every backend (hand detector, hand keypoints, hand regressor, "
                                "face landmarks) is required");
  }
  BootstrapStats local;
  BootstrapStats& st = stats ? *stats : local;
  st = BootstrapStats{};
  const auto start = Clock::now();

  const std::vector<RoiAlpha> rois = ComputeRoiAlpha(camera, people, options_);
  st.rois = static_cast<int>(rois.size());
  ViewProposals view(model_, options_, camera, frame, backends);
  for (const RoiAlpha& roi : rois) view.Add(roi);
  st.proposals = static_cast<int>(view.proposals().size());

  std::vector<PartObservation> kept = KeepAfterNms(std::move(view.proposals()), options_);
  st.kept = static_cast<int>(kept.size());
  st.total_ms = MillisecondsSince(start);
  st.backend_ms = view.backend_ms();
  return kept;
}

std::vector<PersonInView> PredictPeople(const std::vector<PersonInView>& last, const std::vector<PersonInView>& before) {
  std::vector<PersonInView> out = last;
  for (PersonInView& person : out) {
    for (const PersonInView& old : before) {
      if (old.id != person.id || old.joints.cols() != person.joints.cols()) continue;
      for (int j = 0; j < person.joints.cols(); ++j) {
        if (person.joints(3, j) > 0 && old.joints(3, j) > 0) {
          person.joints.col(j).head<3>() += person.joints.col(j).head<3>() - old.joints.col(j).head<3>();
        }
      }
    }
  }
  return out;
}

}  // namespace tcap

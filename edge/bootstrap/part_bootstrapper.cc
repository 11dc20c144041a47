#include "edge/bootstrap/part_bootstrapper.h"

#include <chrono>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>

#include "common/parts/part_scores.h"
#include "common/parts/regressed_hand.h"
#include "edge/bootstrap/double_check_nms.h"

namespace tcap {
namespace {

using Clock = std::chrono::steady_clock;

double Ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }

constexpr int kNoseLandmark = 30;  // iBUG nose tip

// Backends called on the same crop twice (two RoIs catching the same hand) answer once.
struct CropKey {
  double x, y, w, h;
  int side;
  bool operator<(const CropKey& o) const { return std::tie(x, y, w, h, side) < std::tie(o.x, o.y, o.w, o.h, o.side); }
};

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
  double backend_ms = 0;
  const auto timed = [&](auto&& call) {
    const auto t0 = Clock::now();
    auto result = call();
    backend_ms += Ms(t0, Clock::now());
    return result;
  };

  const std::vector<RoiAlpha> rois = ComputeRoiAlpha(camera, people, options_);
  st.rois = static_cast<int>(rois.size());
  std::vector<PartObservation> proposals;
  std::map<CropKey, Eigen::Matrix3Xd> keypoint_cache;
  std::map<CropKey, HandRegression> regression_cache;
  for (const RoiAlpha& roi : rois) {
    if (roi.part == BodyPart::kFace) {
      const std::optional<FaceDetection> face = timed([&] { return backends.faces->Detect(frame, roi.box); });
      if (!face) continue;
      if (face->landmarks.rows() != 3 || face->landmarks.cols() != 68) {
        throw std::invalid_argument("PartBootstrapper: the face backend returned " + std::to_string(face->landmarks.cols()) +
                                    " landmarks, expected 68");
      }
      PartObservation o;
      o.view = frame.view;
      o.person_id = roi.person_id;
      o.part = BodyPart::kFace;
      o.box = face->box;
      o.keypoints = face->landmarks;
      o.zeta = 1.0;  // one modality
      const double diag = std::max(1.0, o.box.Diagonal());
      o.xi = o.keypoints(2, kNoseLandmark) > 0 && roi.body_anchor.x() > -1e8
                 ? CrossScaleScore(roi.body_anchor, o.keypoints.col(kNoseLandmark).head<2>(), diag)
                 : 0.0;
      proposals.push_back(std::move(o));
      continue;
    }
    std::vector<DetectedBox> boxes;
    bool fallback = false;  // the RoI_alpha itself stands in for a detector that found nothing
    if (options_.mode == BootstrapMode::kPerWristBaseline) {
      boxes = {{roi.box, 1.0}};
    } else {
      boxes = timed([&] { return backends.hands->Detect(frame, roi.box); });
      fallback = boxes.empty() && options_.fallback_to_roi_alpha && backends.hands->SearchedLastRoi();
      if (fallback) boxes = {{roi.box, 0.0}};
    }
    // Boxes without a known turn (the RoI itself, a detector without keypoints) get the
    // forearm's: RoI_alpha's centre lies beyond the 3D wrist along it (Eq. 1).
    Eigen::Vector2d wrist;
    if (camera.Project(roi.wrist_world, &wrist)) {
      for (DetectedBox& box : boxes)
        if (!box.angle) box.angle = AngleToUpright(roi.centre - wrist);
    }
    for (const DetectedBox& box : boxes) {
      if (!(box.box.width > 0 && box.box.height > 0)) continue;
      const CropKey crop{box.box.x, box.box.y, box.box.width, box.box.height, -1};
      auto kp = keypoint_cache.find(crop);
      if (kp == keypoint_cache.end()) {
        kp = keypoint_cache.emplace(crop, timed([&] { return backends.hand_keypoints->DetectInBox(frame, box); })).first;
      }
      const Eigen::Matrix3Xd& keypoints = kp->second;
      if (keypoints.rows() != 3 || keypoints.cols() != 21) {
        throw std::invalid_argument("PartBootstrapper: the hand keypoint backend returned " +
                                    std::to_string(keypoints.cols()) + " keypoints, expected 21");
      }
      const CropKey sided{crop.x, crop.y, crop.w, crop.h, static_cast<int>(roi.part)};
      auto rg = regression_cache.find(sided);
      if (rg == regression_cache.end()) {
        rg = regression_cache.emplace(sided, timed([&] { return backends.hand_regressor->Regress(frame, box.box, roi.part); })).first;
      }
      const HandRegression& regression = rg->second;
      PartObservation o;
      o.view = frame.view;
      o.person_id = roi.person_id;
      o.part = roi.part;
      o.box = box.box;
      o.keypoints = keypoints;
      o.regressed_pose = regression.pose;
      o.regressed_orientation = regression.orientation;
      ScoreHandObservation(model_, camera, roi.wrist_world, roi.body_anchor, &o);
      if (fallback && o.zeta + o.xi < options_.fallback_min_score) continue;
      proposals.push_back(std::move(o));
    }
  }
  st.proposals = static_cast<int>(proposals.size());

  std::vector<PartObservation> kept;
  if (options_.mode == BootstrapMode::kPerWristBaseline) {
    kept = std::move(proposals);
  } else {
    std::vector<PartProposal> candidates;
    std::vector<int> index;
    for (size_t i = 0; i < proposals.size(); ++i) {
      const PartObservation& p = proposals[i];
      if (p.zeta + p.xi < options_.min_score) continue;
      candidates.push_back({p.person_id, p.part, p.box, p.zeta + p.xi});
      index.push_back(static_cast<int>(i));
    }
    for (int k : DoubleCheckNms(candidates, options_.nms_iou)) kept.push_back(std::move(proposals[index[k]]));
  }
  st.kept = static_cast<int>(kept.size());
  st.total_ms = Ms(start, Clock::now());
  st.backend_ms = backend_ms;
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

#pragma once
/// @file The synthetic total-capture world: the people of a TotalScenario, posed as bodies
/// of a body model (TotalMotion), seen by a circular rig, with synthetic body detections
/// (detector.h: keypoints + PAFs), hand and face observations (part_detectors.h, occlusion
/// from the depth order of everybody's mesh) and ground truth for every person and joint.
/// Deterministic given the seed; frames are generated on demand and independently.
///
/// The part observations carry the true person id: which tracked person and which side a
/// hand belongs to is the edge's bootstrapping (RoIs, double-check NMS), not the detector's.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "common/body_model/body_model.h"
#include "common/geometry/camera.h"
#include "common/parts/part_observation.h"
#include "common/skeleton/detections.h"
#include "synthetic/detector.h"
#include "synthetic/part_detectors.h"
#include "synthetic/rig.h"
#include "synthetic/total_motion.h"

namespace tcap {

/// Everything that defines a total-capture world.
struct TotalWorldOptions {
  std::string scenario = "gestures";  ///< see TotalScenarioNames()
  int frame_count = 100;              ///< >= 1
  double fps = 25.0;                  ///< > 0
  /// The camera rig; camera_count 0 takes the scenario's own count. Default: 4 m radius,
  /// 2.5 m high, aimed 1.1 m above the centre, 1280 x 960 px, f = 1150 px.
  CircularRigOptions rig = DefaultRig();
  DetectorErrorModel body_errors;     ///< the BODY_25 detector
  PartDetectorErrorModel part_errors; ///< hands and faces
  double render_scale = 0.25;         ///< resolution of the occlusion render (x image size)
  uint64_t seed = 1;

  /// @throws std::invalid_argument naming the first invalid field.
  void Validate() const;
  static CircularRigOptions DefaultRig();
};

/// Ground truth of one person in one frame.
struct TotalTruth {
  int id = -1;
  BodyModelParams params;
  Eigen::Matrix3Xd body25;      ///< 3 x 25 (Body25Layout())
  Eigen::Matrix3Xd left_hand;   ///< 3 x 21
  Eigen::Matrix3Xd right_hand;  ///< 3 x 21
  Eigen::Matrix3Xd face68;      ///< 3 x 68
};

/// One frame of the world.
struct TotalFrame {
  int index = 0;
  double time = 0.0;
  FrameDetections detections;  ///< BODY_25, per camera
  /// candidate_person[view][joint][candidate]: true owner or -1 (see LabelledDetections).
  std::vector<std::vector<std::vector<int>>> candidate_person;
  std::vector<PartObservation> parts;  ///< every detected hand and face; person_id = true id
  /// view_parts[view]: every person's hands and face as that view sees them (for detector
  /// backends that find parts themselves, e.g. the edge's bootstrapping).
  std::vector<std::vector<PartInView>> view_parts;
  std::vector<TotalTruth> truth;       ///< ids 0..K-1 in order
};

/// The world. Construction computes the motion; Frame(t) renders and detects.
class TotalWorld {
 public:
  /// `model` must outlive the world.
  /// @throws std::invalid_argument for invalid options or an unknown scenario.
  TotalWorld(const BodyModel& model, const TotalWorldOptions& options);

  const TotalWorldOptions& options() const { return options_; }
  const TotalScenario& scenario() const { return scenario_; }
  const std::vector<Camera>& cameras() const { return cameras_; }
  int person_count() const { return motion_.person_count(); }
  int frame_count() const { return options_.frame_count; }

  /// Ground truth of frame t. @throws std::out_of_range unless 0 <= t < frame_count().
  std::vector<TotalTruth> Truth(int t) const;
  /// Detections, part observations and truth of frame t. @throws std::out_of_range.
  TotalFrame Frame(int t) const;

 private:
  const BodyModel& model_;
  TotalWorldOptions options_;
  TotalScenario scenario_;
  std::vector<Camera> cameras_;
  TotalMotion motion_;
  std::vector<std::array<Eigen::Matrix<double, 45, 1>, 2>> regression_bias_;  // [person][left, right]
};

}  // namespace tcap

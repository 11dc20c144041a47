#pragma once
/// @file A small synthetic world at skeleton level: BODY_25 people walking, turning,
/// crossing and shaking hands inside a circular camera rig, with synthetic detections and
/// ground truth per frame. Deterministic given the seed; data in, data out.
///
/// The scene (world frame: metres, z up, floor z = 0, rig centred on the origin):
///  - Persons 0 and 1 are the crossing pair. The rig's two most nearly opposite cameras
///    span a chord; person 0 walks along it (0.85 m/s) while person 1 (1.4 m/s) crosses
///    that path 0.3-0.5 m ahead of person 0 at t = 1 s, so for a moment both pelvises lie
///    on the chord: the two end cameras see the pair superimposed, one person hiding
///    the other (closest 3D approach about 0.26 m). The pair has similar statures (within
///    2 cm) so the superposition holds at pelvis height. They then turn, walk towards each
///    other and stand 0.55 m apart, face to face, from t = 2.6 s to 4.2 s; person 0 reaches
///    out its right hand and person 1 answers (hands meet between them, 7 cm apart) from
///    about t = 2.75 s to 4.15 s. The script then plays backwards (the pair walks away
///    and crosses again) and repeats every 6.8 s. With `crossing` false person 1 walks
///    parallel to person 0, 1 m aside, and never crosses; with `interaction` false the
///    pair still meets but nobody reaches.
///  - Persons 2.. walk circles on the far side of the rig centre (alternating rings of
///    0.45 m and 0.9 m radius, opposite directions, 0.9-1.2 m/s), turning continuously;
///    persons 10.. (crowds above 10) an outer ring of 1.35 m.
/// Statures are drawn in [1.6, 1.9] m; bone lengths follow BodyProportions.

#include <Eigen/Core>
#include <cstdint>
#include <utility>
#include <vector>

#include "common/geometry/camera.h"
#include "common/skeleton/detections.h"
#include "common/skeleton/layout.h"
#include "synthetic/body.h"
#include "synthetic/detector.h"

namespace tcap {

/// Everything that defines a synthetic world. Defaults give a 4 s, 3-person, 5-camera scene.
struct SyntheticWorldOptions {
  int person_count = 3;        ///< people, 1..16 (0 and 1 are the crossing pair)
  int camera_count = 5;        ///< cameras on the rig circle, 1..64, named "0", "1", ...
  int frame_count = 100;       ///< frames, >= 1
  double fps = 25.0;           ///< frame rate (Hz), > 0
  double rig_radius = 4.0;     ///< camera circle radius (m), >= 3 (people walk up to about 2.3 m from the centre)
  double camera_height = 2.5;  ///< camera height (m), > 0
  double look_at_height = 1.0; ///< every camera looks at (0, 0, look_at_height) (m)
  int image_width = 1032;      ///< pixels, > 0
  int image_height = 776;      ///< pixels, > 0
  double focal_px = 1000.0;    ///< focal length (pixels), > 0
  double lens_k1 = 0.0;        ///< radial distortion k1 of every camera (OpenCV model), |k1| <= 0.5; 0 = pinhole
  double pixel_noise_sigma = 3.0;          ///< Gaussian 2D noise on true candidates (px per axis)
  double miss_rate = 0.05;                 ///< probability a visible, unoccluded joint has no candidate
  double false_positive_rate = 0.02;       ///< expected spurious candidates per joint type per view
  /// Below this 2D distance (px) between two people's corresponding joints, PAFs leak across people.
  double paf_confusion_distance_px = 40.0;
  double occlusion_radius_px = 15.0;       ///< a nearer person's segment within this distance hides a joint (px)
  double occlusion_miss_rate = 0.8;        ///< probability an occluded joint has no candidate
  double left_right_flip_rate = 0.0;       ///< probability per person and view of a whole-body left/right swap
  bool crossing = true;        ///< persons 0 and 1 cross each other's path (superimposed in two views)
  bool interaction = true;     ///< persons 0 and 1 shake hands when they meet
  uint64_t seed = 1;           ///< seeds statures, walking variations and all detector noise

  /// @throws std::invalid_argument whose message names the first invalid field.
  void Validate() const;
  /// The detector part of the options.
  DetectorErrorModel ErrorModel() const;
};

/// One person of the world.
struct SyntheticPerson {
  int id = -1;            ///< stable id, equal to its index
  double stature = 1.75;  ///< m
};

/// One frame: detections per camera, their ground-truth owners and the 3D truth.
struct SyntheticFrame {
  int index = 0;       ///< frame number
  double time = 0.0;   ///< s, index / fps
  FrameDetections detections;  ///< per camera, in Body25Layout()
  /// candidate_person[view][joint][candidate]: id of the person that produced the
  /// candidate, or -1 for a false positive (see LabelledDetections::owner).
  std::vector<std::vector<std::vector<int>>> candidate_person;
  /// One Skeleton3D per person, ids 0..K-1 in order, 25 joints, confidence 1.
  std::vector<Skeleton3D> truth;
};

/// The synthetic world. Construction precomputes the motion (cheap); frames are
/// generated on demand, each from its own random stream, so Frame(t) does not depend on
/// which frames were generated before.
class SyntheticWorld {
 public:
  /// @throws std::invalid_argument for invalid options.
  explicit SyntheticWorld(const SyntheticWorldOptions& options);

  const SyntheticWorldOptions& options() const { return options_; }
  /// Always Body25Layout().
  const SkeletonLayout& layout() const;
  const std::vector<Camera>& cameras() const { return cameras_; }
  const std::vector<SyntheticPerson>& people() const { return people_; }
  int frame_count() const { return options_.frame_count; }
  /// The two cameras at the ends of the crossing chord, or {-1, -1} with fewer than two cameras.
  std::pair<int, int> crossing_views() const { return crossing_views_; }

  /// Ground-truth skeletons of frame t (no detections: cheaper than Frame()).
  /// @throws std::out_of_range unless 0 <= t < frame_count().
  std::vector<Skeleton3D> Truth(int t) const;
  /// Detections and truth of frame t. @throws std::out_of_range unless 0 <= t < frame_count().
  SyntheticFrame Frame(int t) const;
  /// Frame(t).detections[camera] alone, at a camera's share of the cost.
  /// @throws std::out_of_range unless 0 <= t < frame_count(); std::invalid_argument for a
  /// camera outside the rig.
  ViewDetections CameraDetections(int t, int camera) const;
  /// All frames in order.
  std::vector<SyntheticFrame> Generate() const;

 private:
  std::vector<Eigen::Matrix3Xd> Pose(int t) const;

  SyntheticWorldOptions options_;
  std::vector<Camera> cameras_;
  std::vector<SyntheticPerson> people_;
  std::pair<int, int> crossing_views_{-1, -1};
  std::vector<std::vector<BodyState>> states_;  // [person][frame]
  std::vector<double> reach_start_;              // per person: s into the pair's period, < 0 = never reaches
  double pair_period_ = 0.0;
};

}  // namespace tcap

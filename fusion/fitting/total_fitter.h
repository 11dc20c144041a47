#pragma once
/// @file The two-stage fit of every tracked person of a frame, people in parallel, each
/// warm-started from its own previous fit (persistent ids from the 4D association).

#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "common/body_model/body_model.h"
#include "common/geometry/camera.h"
#include "common/parts/part_observation.h"
#include "common/skeleton/detections.h"
#include "fusion/fitting/fitting_options.h"
#include "fusion/fitting/person_fitter.h"

namespace tcap {

/// One fitted person of a frame.
struct FittedBody {
  int id = -1;
  BodyModelParams params;
  double stage1_ms = 0.0;
  double stage2_ms = 0.0;
  int hand_views = 0;       ///< hand observations stage 2 used (both sides)
  int left_hand_views = 0;  ///< of those, left hands
  int face_views = 0;       ///< face observations stage 2 used
};

/// The fitted body's BODY_25 keypoints (3 x 25, world metres) and which of them the hands
/// and face made better than the skeleton they were fitted to: a wrist where that hand's
/// keypoints were fitted, nose, eyes and ears where the face was. What
/// FourDAssociator::RefineJoints takes (Zhang et al., ICCV 2021, Section 6: the fitted
/// hands and head refine the body skeleton's extremities).
/// @throws std::invalid_argument for a model without BODY_25 keypoints.
std::pair<Eigen::Matrix3Xd, std::vector<bool>> RefinedExtremities(const BodyModel& model, const FittedBody& body);

/// Fits the people of successive frames. Not thread-safe itself; it runs its own worker
/// threads, one PersonFitter each.
class TotalFitter {
 public:
  /// `model` must outlive the fitter.
  /// @throws std::invalid_argument for invalid options, an empty rig or a model without BODY_25 keypoints.
  TotalFitter(const BodyModel& model, std::vector<Camera> cameras, FittingOptions options = {});
  ~TotalFitter();

  /// Fits every skeleton (BODY_25) with the part observations whose person_id equals its
  /// id. Returns one FittedBody per skeleton, in the same order. People not seen for
  /// `forget_after_frames` calls lose their warm start.
  std::vector<FittedBody> Fit(const std::vector<Skeleton3D>& skeletons, const std::vector<PartObservation>& parts);

  const FittingOptions& options() const { return options_; }
  const BodyModel& model() const { return model_; }

  static constexpr int forget_after_frames = 25;

 private:
  const BodyModel& model_;
  std::vector<Camera> cameras_;
  FittingOptions options_;
  std::vector<std::unique_ptr<PersonFitter>> fitters_;  // one per worker
  struct Memory {
    BodyModelParams params;
    int last_frame = 0;
  };
  std::map<int, Memory> previous_;
  int frame_ = 0;
};

}  // namespace tcap

#pragma once
/// @file Hand and face bootstrapping in one view (Zhang et al., ICCV 2021, Section 4):
/// RoI_alpha from the 3D skeletons, RoI_beta from the hand detector inside it, keypoints
/// and pose regression on every RoI_beta, the cross-modality (zeta, Eq. 2) and cross-scale
/// (xi, Eq. 3) scores, and the double-check NMS; faces the same way with 68 landmarks.
/// The retained proposals become PartObservations for fusion's stage-2 fit.

#include <vector>

#include "common/body_model/body_model.h"
#include "common/geometry/camera.h"
#include "common/parts/part_observation.h"
#include "edge/bootstrap/bootstrap_options.h"
#include "edge/bootstrap/part_backends.h"
#include "edge/bootstrap/roi_alpha.h"

namespace tcap {

/// What one Run() did.
struct BootstrapStats {
  int rois = 0;        ///< RoI_alpha made
  int proposals = 0;   ///< scored proposals (hands and faces)
  int kept = 0;        ///< observations returned
  double total_ms = 0.0;    ///< the whole call
  double backend_ms = 0.0;  ///< inside the backends (the networks)
  /// RoIs, scores and NMS: total - backends (the bootstrapping's own cost).
  double OwnMs() const { return total_ms - backend_ms; }
};

/// Runs bootstrapping for one view. Stateless between calls; thread-safe if the backends are.
class PartBootstrapper {
 public:
  /// `hand_model` (whose mean-shape hands place the regressions for zeta) must outlive it.
  /// @throws std::invalid_argument for invalid options or a model without hand keypoints.
  PartBootstrapper(const BodyModel& hand_model, BootstrapOptions options = {});

  /// The observations of `frame` (camera `camera`) for `people` (their skeletons of this
  /// frame, or predicted ones; see PredictPeople), person_id = the skeleton's id.
  /// @throws std::invalid_argument when a backend is missing or returns malformed output.
  std::vector<PartObservation> Run(const Camera& camera, const ViewFrame& frame, const std::vector<PersonInView>& people,
                                   const PartBackends& backends, BootstrapStats* stats = nullptr) const;

  const BootstrapOptions& options() const { return options_; }

 private:
  const BodyModel& model_;
  BootstrapOptions options_;
};

/// The pipelined mode's input: people of frame t - 1 moved forward to frame t by their
/// velocity between t - 2 and t - 1 (constant velocity; `before` may be empty, then the
/// people stay where they were). Matching is by id; associations are kept from t - 1.
std::vector<PersonInView> PredictPeople(const std::vector<PersonInView>& last, const std::vector<PersonInView>& before);

}  // namespace tcap

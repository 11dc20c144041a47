#include "fusion/association/association_options.h"

#include <stdexcept>
#include <string>

namespace tcap {

void AssociationOptions::Validate() const {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("AssociationOptions: ") + what);
  };
  require(track_distance > 0, "track_distance must be > 0 (metres)");
  require(track_weight >= 0 && paf_weight >= 0 && track_weight + paf_weight > 0,
          "track_weight and paf_weight must be >= 0 and not both 0");
  require(min_paf >= 0, "min_paf must be >= 0");
  require(min_assignment_score >= 0 && min_assignment_score <= 1, "min_assignment_score must be in [0, 1]");
  require(min_swap_paf_gain >= 0, "min_swap_paf_gain must be >= 0");
  require(min_swap_views >= 1, "min_swap_views must be >= 1");
  require(match_distance > 0, "match_distance must be > 0 (metres)");
  require(min_match_score >= 0 && min_match_score <= 1, "min_match_score must be in [0, 1]");
  require(min_common_joints >= 1, "min_common_joints must be >= 1");
  require(min_parsed_joints >= 2, "min_parsed_joints must be >= 2");
  require(min_birth_views >= 2, "min_birth_views must be >= 2");
  require(min_birth_joints >= 1, "min_birth_joints must be >= 1");
  require(min_denying_views >= 0, "min_denying_views must be >= 0 (0: no birth is refused)");
  require(duplicate_distance >= 0, "duplicate_distance must be >= 0");
  require(duplicate_track_distance >= 0, "duplicate_track_distance must be >= 0");
  require(max_limb_length > 0, "max_limb_length must be > 0 (metres)");
  require(min_tracked_joints >= 1, "min_tracked_joints must be >= 1");
  require(min_completion_views >= 2, "min_completion_views must be >= 2 (a triangulation needs two views)");
  require(completion_threshold_px > 0, "completion_threshold_px must be > 0 (pixels)");
  require(ghost_fraction > 0 && ghost_fraction <= 1, "ghost_fraction must be in (0, 1]");
  require(ghost_ray_distance > 0, "ghost_ray_distance must be > 0 (metres)");
  require(max_missed_frames >= 0, "max_missed_frames must be >= 0");
  require(reid_frames >= 0, "reid_frames must be >= 0");
  require(reid_distance >= 0, "reid_distance must be >= 0");
  require(reid_speed >= 0, "reid_speed must be >= 0 (m/s)");
  require(reid_max_distance >= reid_distance, "reid_max_distance must be >= reid_distance");
  require(bone_tolerance_fraction >= 0 && bone_tolerance_min >= 0, "bone tolerances must be >= 0");
  require(bone_min_samples >= 1 && bone_window >= bone_min_samples, "need 1 <= bone_min_samples <= bone_window");
  require(bone_relearn_frames >= 1, "bone_relearn_frames must be >= 1");
  require(joint_hold_frames >= 0, "joint_hold_frames must be >= 0");
  require(frame_rate_hz > 0, "frame_rate_hz must be > 0");
  smoothing_filter.Validate();
  triangulation.Validate();
}

}  // namespace tcap

#include "fusion/association/association_options.h"

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "tests/support/unit_test_util.h"

namespace tcap {
namespace {

TEST(UnitAssociationOptions, DefaultsAreValid) { EXPECT_NO_THROW(AssociationOptions{}.Validate()); }

TEST(UnitAssociationOptions, BoundaryValuesAreAccepted) {
  AssociationOptions o;
  o.track_weight = 0;  // one weight may be 0
  o.min_paf = 0;
  o.min_assignment_score = 1;
  o.min_match_score = 0;
  o.bone_min_samples = o.bone_window = 7;
  o.joint_hold_frames = 0;
  o.max_missed_frames = 0;
  o.min_swap_paf_gain = 0;
  o.min_swap_views = 1;
  o.min_denying_views = 0;
  o.ghost_fraction = 1;
  o.min_completion_views = 2;
  o.smoothing_filter.beta = 0;
  EXPECT_NO_THROW(o.Validate());
}

TEST(UnitAssociationOptions, ValidateNamesTheOffendingField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    const char* field;  // expected in the message
    std::function<void(AssociationOptions&)> spoil;
  };
  const std::vector<Case> cases = {
      {"track_distance", [](AssociationOptions& o) { o.track_distance = 0; }},
      {"track_distance", [=](AssociationOptions& o) { o.track_distance = nan; }},
      {"track_weight", [](AssociationOptions& o) { o.track_weight = -1; }},
      {"paf_weight", [](AssociationOptions& o) { o.track_weight = o.paf_weight = 0; }},
      {"min_paf", [](AssociationOptions& o) { o.min_paf = -0.1; }},
      {"min_assignment_score", [](AssociationOptions& o) { o.min_assignment_score = 1.5; }},
      {"min_swap_paf_gain", [](AssociationOptions& o) { o.min_swap_paf_gain = -0.1; }},
      {"min_swap_paf_gain", [=](AssociationOptions& o) { o.min_swap_paf_gain = nan; }},
      {"min_swap_views", [](AssociationOptions& o) { o.min_swap_views = 0; }},
      {"match_distance", [](AssociationOptions& o) { o.match_distance = -0.1; }},
      {"min_match_score", [](AssociationOptions& o) { o.min_match_score = -0.5; }},
      {"min_common_joints", [](AssociationOptions& o) { o.min_common_joints = 0; }},
      {"min_parsed_joints", [](AssociationOptions& o) { o.min_parsed_joints = 1; }},
      {"min_birth_views", [](AssociationOptions& o) { o.min_birth_views = 1; }},
      {"min_birth_joints", [](AssociationOptions& o) { o.min_birth_joints = 0; }},
      {"min_denying_views", [](AssociationOptions& o) { o.min_denying_views = -1; }},
      {"min_completion_views", [](AssociationOptions& o) { o.min_completion_views = 1; }},
      {"completion_threshold_px", [=](AssociationOptions& o) { o.completion_threshold_px = nan; }},
      {"duplicate_distance", [](AssociationOptions& o) { o.duplicate_distance = -1; }},
      {"max_limb_length", [](AssociationOptions& o) { o.max_limb_length = 0; }},
      {"min_tracked_joints", [](AssociationOptions& o) { o.min_tracked_joints = 0; }},
      {"ghost_fraction", [](AssociationOptions& o) { o.ghost_fraction = 0; }},
      {"ghost_fraction", [](AssociationOptions& o) { o.ghost_fraction = 1.1; }},
      {"ghost_fraction", [=](AssociationOptions& o) { o.ghost_fraction = nan; }},
      {"ghost_ray_distance", [](AssociationOptions& o) { o.ghost_ray_distance = 0; }},
      {"max_missed_frames", [](AssociationOptions& o) { o.max_missed_frames = -1; }},
      {"reid_frames", [](AssociationOptions& o) { o.reid_frames = -1; }},
      {"reid_distance", [](AssociationOptions& o) { o.reid_distance = -0.1; }},
      {"reid_speed", [](AssociationOptions& o) { o.reid_speed = -1; }},
      {"reid_max_distance", [](AssociationOptions& o) { o.reid_max_distance = o.reid_distance - 0.1; }},
      {"bone tolerances", [](AssociationOptions& o) { o.bone_tolerance_fraction = -0.1; }},
      {"bone tolerances", [](AssociationOptions& o) { o.bone_tolerance_min = -0.1; }},
      {"bone_min_samples", [](AssociationOptions& o) { o.bone_min_samples = 0; }},
      {"bone_window", [](AssociationOptions& o) { o.bone_window = o.bone_min_samples - 1; }},
      {"bone_relearn_frames", [](AssociationOptions& o) { o.bone_relearn_frames = 0; }},
      {"joint_hold_frames", [](AssociationOptions& o) { o.joint_hold_frames = -1; }},
      {"frame_rate_hz", [](AssociationOptions& o) { o.frame_rate_hz = 0; }},
      // Nested options are validated too.
      {"min_cutoff_hz", [](AssociationOptions& o) { o.smoothing_filter.min_cutoff_hz = 0; }},
      {"beta", [](AssociationOptions& o) { o.smoothing_filter.beta = -1; }},
      {"min_views", [](AssociationOptions& o) { o.triangulation.min_views = 1; }},
      {"outlier_threshold_px", [](AssociationOptions& o) { o.triangulation.outlier_threshold_px = -1; }},
  };
  for (const Case& c : cases) {
    AssociationOptions o;
    c.spoil(o);
    const std::string message = unit::InvalidArgumentMessage([&] { o.Validate(); });
    EXPECT_NE(message.find(c.field), std::string::npos) << "'" << message << "' should name " << c.field;
  }
}

}  // namespace
}  // namespace tcap

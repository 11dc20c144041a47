#pragma once
/// @file What marker exports (TRC now) write: one person's 3D keypoints as named markers
/// over consecutive run frames.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "fusion/export/run_outputs.h"

namespace tcap::exporter {

/// One person's markers over consecutive run frames.
struct MarkerTrack {
  int person_id = 0;
  int first_frame = 0;              ///< run frame of frames[0]
  std::vector<std::string> names;   ///< one per marker, the keypoint layout's joint names
  /// Per frame, 4 x markers: x, y, z (tcap world, m) and a confidence; a marker with
  /// confidence 0 was not measured. A frame without the person has confidence 0 throughout.
  std::vector<Eigen::Matrix4Xd> frames;

  int marker_count() const { return static_cast<int>(names.size()); }
  int frame_count() const { return static_cast<int>(frames.size()); }
};

/// The skeletons of `track` as markers named by their layout (25 keypoints: BODY_25, 17:
/// COCO-17, 15: Shelf-15; common/skeleton/layout.h), first to last frame of the track.
/// @throws std::invalid_argument naming the person when the track has no skeleton, or
/// skeletons of a keypoint count no layout has or of two counts.
MarkerTrack MarkersOfPerson(const PersonTrack& track);

}  // namespace tcap::exporter

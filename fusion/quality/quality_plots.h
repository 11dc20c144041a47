#pragma once
/// @file The quality report's pictures (PNG): reprojection error and match rate per
/// joint x camera, bone-length CV and left/right asymmetry per bone x person, the track
/// timeline (ids x frames) and the jitter per joint x person.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "fusion/quality/quality_report.h"

namespace tcap::quality {

/// One picture and the file name it is written under.
struct QualityPlot {
  std::string file_name;  ///< e.g. "reprojection.png"
  cv::Mat image;          ///< 8-bit BGR
};

/// The people a per-person plot shows at most (the longest tracks); the timeline shows
/// up to kTimelineRows ids.
inline constexpr std::size_t kPlotPeople = 6, kTimelineRows = 30;

/// Draws reprojection.png, bones.png, timeline.png and jitter.png. Per-person plots show
/// the kPlotPeople longest tracks with >= options.min_track_frames frames.
std::vector<QualityPlot> DrawQualityPlots(const QualityReport& report);

/// Draws the plots and writes them as PNG into `dir` (created when missing); returns the
/// paths written. @throws IoError naming a file that cannot be written.
std::vector<std::string> WriteQualityPlots(const QualityReport& report, const std::string& dir);

}  // namespace tcap::quality

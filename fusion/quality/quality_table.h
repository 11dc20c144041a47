#pragma once
/// @file The quality report as text: a compact table for the terminal and the one-line
/// summary `tcap report` and `tcap process` end with.

#include <ostream>
#include <string>

#include "fusion/quality/quality_report.h"

namespace tcap::quality {

/// Prints the run line, reprojection per camera (median, p90, matched / projected), the
/// worst joints, and one row per person (frames, timeline runs, median bone CV,
/// asymmetry, jitter, speed, hand and face rates). People beyond the 20 longest tracks
/// are counted, not listed. Unknown figures print as "-".
void PrintQualityTable(const QualityReport& report, std::ostream& out);

/// One line: people, the main id's share of the frames, median reprojection error and
/// match rate, median bone CV (and the main id's own when there are several people) and
/// the hand/face observation rates.
std::string QualitySummaryLine(const QualityReport& report);

}  // namespace tcap::quality

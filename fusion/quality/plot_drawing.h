#pragma once
/// @file Minimal chart drawing on OpenCV images for the quality report's PNGs: a
/// coloured table of numbers, horizontal grouped bars and a presence timeline. Every
/// chart has a title and labelled axes; white background, dark text.

#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

namespace tcap::quality {

/// A table of numbers whose cells are coloured from green (`good`) to red (`bad`); NaN
/// cells are grey and show "-". `good` may be larger than `bad` (e.g. a match rate).
struct HeatTable {
  std::string title;
  std::string corner;                     ///< text over the row labels (what the rows are)
  std::vector<std::string> row_labels;
  std::vector<std::string> column_labels;
  std::vector<std::vector<double>> values;  ///< values[row][column]
  double good = 0.0, bad = 1.0;
  double scale = 1.0;                     ///< cells show value * scale (e.g. 100 for %)
  int digits = 1;                         ///< decimals shown
  int summary_rows = 0;         ///< the last rows summarise the others: a rule above them
  bool summary_column = false;  ///< the last column summarises the others: a rule left of it
};

/// Draws `table`. @throws std::invalid_argument when `values` is not rows x columns.
cv::Mat DrawHeatTable(const HeatTable& table);

/// One series of a BarChart: a name (legend) and one value per category (NaN: no bar).
struct BarSeries {
  std::string name;
  std::vector<double> values;
};

/// Horizontal grouped bars: one row per category, one bar per series, value axis along x.
struct BarChart {
  std::string title;
  std::string value_label;                 ///< x axis title, with units
  std::vector<std::string> categories;
  std::vector<BarSeries> series;
};

/// Draws `chart` (value axis from 0 to a round number above the largest value).
/// @throws std::invalid_argument when a series does not have one value per category.
cv::Mat DrawBarChart(const BarChart& chart);

/// One row of a Timeline: a label and the [first, last] runs (inclusive) it is present.
struct TimelineRow {
  std::string label;
  std::vector<std::pair<long long, long long>> runs;
  std::string note;  ///< printed right of the row (e.g. its share of the frames)
};

/// Rows over a frame axis [first, last].
struct Timeline {
  std::string title;
  std::string axis_label;  ///< the frame axis title
  long long first = 0, last = 0;
  std::vector<TimelineRow> rows;
};

/// Draws `timeline` with one bar per run.
cv::Mat DrawTimeline(const Timeline& timeline);

}  // namespace tcap::quality

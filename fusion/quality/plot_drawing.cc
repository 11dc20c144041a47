#include "fusion/quality/plot_drawing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace tcap::quality {
namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kTextScale = 0.45, kTitleScale = 0.6;
constexpr int kMargin = 14, kTitleHeight = 34;
const cv::Scalar kWhite(255, 255, 255), kText(30, 30, 30), kGrid(225, 225, 225), kAxis(90, 90, 90),
    kMissing(215, 215, 215);
// Tableau-like series colours (BGR).
const cv::Scalar kPalette[] = {{180, 119, 31}, {14, 127, 255}, {44, 160, 44}, {40, 39, 214},
                               {189, 103, 148}, {75, 86, 140}, {194, 119, 227}, {127, 127, 127}};

enum class Align { kLeft, kCentre, kRight };

cv::Size TextSize(const std::string& text, double scale = kTextScale) {
  int baseline = 0;
  return cv::getTextSize(text, kFont, scale, 1, &baseline);
}

/// Draws `text` with its vertical centre at `y`, aligned on `x`.
void Text(cv::Mat& img, const std::string& text, int x, int y, Align align, double scale = kTextScale,
          const cv::Scalar& colour = kText) {
  const cv::Size size = TextSize(text, scale);
  if (align == Align::kCentre) x -= size.width / 2;
  if (align == Align::kRight) x -= size.width;
  cv::putText(img, text, cv::Point(x, y + size.height / 2), kFont, scale, colour, 1, cv::LINE_AA);
}

int WidestText(const std::vector<std::string>& texts) {
  int widest = 0;
  for (const std::string& t : texts) widest = std::max(widest, TextSize(t).width);
  return widest;
}

std::string Format(double v, int digits) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

/// Green at t = 0, yellow at 0.5, red at 1 (BGR), t clamped.
cv::Scalar Ramp(double t) {
  t = std::clamp(t, 0.0, 1.0);
  const double r = t < 0.5 ? 2 * t : 1.0, g = t < 0.5 ? 1.0 : 2 * (1 - t);
  return cv::Scalar(110, 110 + 120 * g, 110 + 145 * r);
}

/// A round tick step (1, 2 or 5 x 10^k) giving about five ticks up to `max`.
double TickStep(double max) {
  if (!(max > 0)) return 1.0;
  const double raw = max / 5.0, power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * power >= raw) return m * power;
  return 10.0 * power;
}

/// A tick label of an axis with ticks `step` apart: up to 4 significant digits, no
/// trailing zeros ("0.25", "120"), and 0 for rounding residue next to zero.
std::string TickLabel(double v, double step) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", std::abs(v) < 1e-6 * step ? 0.0 : v);
  return buffer;
}

cv::Mat Canvas(int width, int height, const std::string& title) {
  cv::Mat img(height, std::max(width, TextSize(title, kTitleScale).width + 2 * kMargin), CV_8UC3, kWhite);
  Text(img, title, kMargin, kTitleHeight / 2 + 4, Align::kLeft, kTitleScale);
  return img;
}

/// A horizontal colour bar from `good` to `bad` with its end values, at (x, y).
void DrawColourKey(cv::Mat& img, int x, int y, const HeatTable& table) {
  const int width = 160, height = 10;
  Text(img, "colour:", x, y + height / 2, Align::kLeft);
  x += TextSize("colour: ").width;
  Text(img, Format(table.good * table.scale, table.digits), x, y + height / 2, Align::kLeft);
  x += TextSize(Format(table.good * table.scale, table.digits)).width + 6;
  for (int i = 0; i < width; ++i)
    cv::line(img, {x + i, y}, {x + i, y + height}, Ramp(static_cast<double>(i) / (width - 1)));
  Text(img, Format(table.bad * table.scale, table.digits), x + width + 6, y + height / 2, Align::kLeft);
}

/// The x pixel of `value` on an axis of `length` pixels from 0 to `max`.
int AxisX(double value, double max, int x0, int length) { return x0 + static_cast<int>(std::lround(value / max * length)); }

/// Vertical grid lines and labelled ticks of [0, max] (or [first, first + max]) along x.
void DrawValueAxis(cv::Mat& img, int x0, int length, int top, int bottom, double max, double first, const std::string& label) {
  const double step = TickStep(max);
  for (double v = 0; v <= max + 1e-9 * step; v += step) {
    const int x = AxisX(v, max, x0, length);
    cv::line(img, {x, top}, {x, bottom}, kGrid);
    Text(img, TickLabel(first + v, step), x, bottom + 12, Align::kCentre);
  }
  cv::line(img, {x0, bottom}, {x0 + length, bottom}, kAxis);
  cv::line(img, {x0, top}, {x0, bottom}, kAxis);
  Text(img, label, x0 + length / 2, bottom + 32, Align::kCentre);
}

}  // namespace

cv::Mat DrawHeatTable(const HeatTable& table) {
  const std::size_t rows = table.row_labels.size(), columns = table.column_labels.size();
  if (table.values.size() != rows) throw std::invalid_argument("HeatTable: values needs one row per row label");
  for (const auto& row : table.values)
    if (row.size() != columns) throw std::invalid_argument("HeatTable: values needs one column per column label");
  const int label_width = std::max(WidestText(table.row_labels), TextSize(table.corner).width) + 12;
  const int cell_width = std::max(56, WidestText(table.column_labels) + 12), cell_height = 20, header = 24;
  const int top = kTitleHeight + header, left = kMargin + label_width;
  cv::Mat img = Canvas(left + static_cast<int>(columns) * cell_width + kMargin,
                       top + static_cast<int>(rows) * cell_height + 40, table.title);
  Text(img, table.corner, kMargin, kTitleHeight + header / 2, Align::kLeft);
  for (std::size_t c = 0; c < columns; ++c)
    Text(img, table.column_labels[c], left + static_cast<int>(c) * cell_width + cell_width / 2, kTitleHeight + header / 2,
         Align::kCentre);
  for (std::size_t r = 0; r < rows; ++r) {
    const int y = top + static_cast<int>(r) * cell_height;
    Text(img, table.row_labels[r], left - 8, y + cell_height / 2, Align::kRight);
    for (std::size_t c = 0; c < columns; ++c) {
      const double v = table.values[r][c];
      const cv::Rect cell(left + static_cast<int>(c) * cell_width, y, cell_width, cell_height);
      const bool known = std::isfinite(v);
      cv::rectangle(img, cell, known ? Ramp((v - table.good) / (table.bad - table.good)) : kMissing, cv::FILLED);
      cv::rectangle(img, cell, kWhite, 1);
      Text(img, known ? Format(v * table.scale, table.digits) : "-", cell.x + cell_width / 2, y + cell_height / 2,
           Align::kCentre);
    }
  }
  const cv::Rect grid(left, top, static_cast<int>(columns) * cell_width, static_cast<int>(rows) * cell_height);
  if (table.summary_rows > 0 && static_cast<int>(rows) > table.summary_rows) {
    const int y = grid.br().y - table.summary_rows * cell_height;
    cv::line(img, {grid.x, y}, {grid.br().x, y}, kAxis, 2);
  }
  if (table.summary_column && columns > 1)
    cv::line(img, {grid.br().x - cell_width, grid.y}, {grid.br().x - cell_width, grid.br().y}, kAxis, 2);
  DrawColourKey(img, kMargin, top + static_cast<int>(rows) * cell_height + 16, table);
  return img;
}

cv::Mat DrawBarChart(const BarChart& chart) {
  double max = 0.0;
  for (const BarSeries& s : chart.series) {
    if (s.values.size() != chart.categories.size())
      throw std::invalid_argument("BarChart: series '" + s.name + "' needs one value per category");
    for (double v : s.values)
      if (std::isfinite(v)) max = std::max(max, v);
  }
  // Values of a few 1e-9 are rounding residue (a still or uniformly moving joint): axis to 1.
  max = max > 1e-9 ? TickStep(max) * std::ceil(max / TickStep(max)) : 1.0;
  const int series = std::max<int>(1, static_cast<int>(chart.series.size()));
  const int bar = series == 1 ? 12 : std::max(5, 16 - 2 * series), row = series * bar + 6, length = 480;
  const int label_width = WidestText(chart.categories) + 12, legend = 22;
  const int top = kTitleHeight + legend, left = kMargin + label_width;
  const int bottom = top + static_cast<int>(chart.categories.size()) * row;
  cv::Mat img = Canvas(left + length + 3 * kMargin, bottom + 46, chart.title);
  DrawValueAxis(img, left, length, top, bottom, max, 0.0, chart.value_label);
  for (int s = 0, x = kMargin; s < static_cast<int>(chart.series.size()); ++s) {
    cv::rectangle(img, cv::Rect(x, kTitleHeight + 4, 12, 12), kPalette[s % 8], cv::FILLED);
    Text(img, chart.series[s].name, x + 16, kTitleHeight + 10, Align::kLeft);
    x += 16 + TextSize(chart.series[s].name).width + 14;
  }
  for (std::size_t c = 0; c < chart.categories.size(); ++c) {
    const int y = top + static_cast<int>(c) * row;
    Text(img, chart.categories[c], left - 8, y + row / 2, Align::kRight);
    for (int s = 0; s < static_cast<int>(chart.series.size()); ++s) {
      const double v = chart.series[s].values[c];
      if (!std::isfinite(v)) continue;
      const int x1 = std::max(left + 1, AxisX(v, max, left, length));
      cv::rectangle(img, cv::Rect(cv::Point(left + 1, y + 3 + s * bar), cv::Point(x1, y + 2 + (s + 1) * bar)),
                    kPalette[s % 8], cv::FILLED);
    }
  }
  return img;
}

cv::Mat DrawTimeline(const Timeline& timeline) {
  std::vector<std::string> labels, notes;
  for (const TimelineRow& r : timeline.rows) {
    labels.push_back(r.label);
    notes.push_back(r.note);
  }
  const int label_width = WidestText(labels) + 12, note_width = WidestText(notes) + 12, length = 720, row = 22;
  const int top = kTitleHeight + 6, left = kMargin + label_width;
  const int bottom = top + std::max<int>(1, static_cast<int>(timeline.rows.size())) * row;
  const double span = static_cast<double>(std::max(1LL, timeline.last - timeline.first + 1));
  cv::Mat img = Canvas(left + length + note_width + 2 * kMargin, bottom + 46, timeline.title);
  DrawValueAxis(img, left, length, top, bottom, span, static_cast<double>(timeline.first), timeline.axis_label);
  for (std::size_t r = 0; r < timeline.rows.size(); ++r) {
    const int y = top + static_cast<int>(r) * row;
    Text(img, timeline.rows[r].label, left - 8, y + row / 2, Align::kRight);
    for (const auto& [first, last] : timeline.rows[r].runs) {
      const int x0 = AxisX(static_cast<double>(first - timeline.first), span, left, length);
      const int x1 = AxisX(static_cast<double>(last + 1 - timeline.first), span, left, length);
      cv::rectangle(img, cv::Rect(cv::Point(x0, y + 4), cv::Point(std::max(x0 + 1, x1), y + row - 4)), kPalette[r % 8],
                    cv::FILLED);
    }
    Text(img, timeline.rows[r].note, left + length + 10, y + row / 2, Align::kLeft);
  }
  return img;
}

}  // namespace tcap::quality

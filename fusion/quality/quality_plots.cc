#include "fusion/quality/quality_plots.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "common/io/io_error.h"
#include "fusion/quality/plot_drawing.h"

namespace tcap::quality {
namespace {

std::string Percent(double fraction) { return std::to_string(static_cast<int>(std::lround(100.0 * fraction))) + "%"; }

/// The tracks a per-person plot shows: the longest ones with enough frames.
std::vector<const TrackReport*> PlotPeople(const QualityReport& r, std::size_t most) {
  std::vector<const TrackReport*> people;
  for (const TrackReport& t : r.people)
    if (static_cast<int>(t.frames) >= r.options.min_track_frames) people.push_back(&t);
  std::stable_sort(people.begin(), people.end(), [](const TrackReport* a, const TrackReport* b) { return a->frames > b->frames; });
  if (people.size() > most) people.resize(most);
  return people;
}

/// Places `images` side by side, padding the shorter ones with white at the bottom.
cv::Mat SideBySide(const std::vector<cv::Mat>& images) {
  int height = 0;
  for (const cv::Mat& m : images) height = std::max(height, m.rows);
  std::vector<cv::Mat> padded;
  for (const cv::Mat& m : images) {
    cv::Mat p;
    cv::copyMakeBorder(m, p, 0, height - m.rows, 0, 0, cv::BORDER_CONSTANT, cv::Scalar(255, 255, 255));
    padded.push_back(p);
  }
  cv::Mat out;
  cv::hconcat(padded, out);
  return out;
}

/// "LShoulder-LElbow" -> "Shoulder-Elbow": the name of a mirrored pair.
std::string WithoutSide(const std::string& bone) {
  std::string out;
  for (std::size_t i = 0; i < bone.size(); ++i) {
    const bool starts_name = i == 0 || bone[i - 1] == '-';
    const bool side = (bone[i] == 'L' || bone[i] == 'R') && i + 1 < bone.size() && std::isupper(static_cast<unsigned char>(bone[i + 1]));
    if (!(starts_name && side)) out += bone[i];
  }
  return out;
}

/// An empty table with its title, corner, colour scale and number format.
HeatTable Table(std::string title, std::string corner, double good, double bad, double scale, int digits) {
  HeatTable t;
  t.title = std::move(title);
  t.corner = std::move(corner);
  t.good = good;
  t.bad = bad;
  t.scale = scale;
  t.digits = digits;
  t.summary_rows = 1;  // every table here ends with an "all" or "median" row
  return t;
}

cv::Mat ReprojectionPlot(const QualityReport& r) {
  HeatTable px = Table("Median reprojection error (px) vs nearest 2D detection", "joint \\ camera", 2.0, 20.0, 1.0, 1);
  HeatTable rate = Table("Matched detections (% of in-image joints)", "joint \\ camera", 1.0, 0.5, 100.0, 0);
  px.row_labels = r.joint_names;
  px.row_labels.push_back("all");
  for (const std::string& c : r.camera_names) px.column_labels.push_back(c);
  px.column_labels.push_back("all");
  px.summary_column = rate.summary_column = true;
  rate.row_labels = px.row_labels;
  rate.column_labels = px.column_labels;
  for (std::size_t j = 0; j <= r.joint_names.size(); ++j) {
    std::vector<double> medians, rates;
    for (const CameraReprojection& c : r.reprojection.cameras) {
      const ErrorStats& s = j < r.joint_names.size() ? c.joints[j] : c.all;
      medians.push_back(s.median_px);
      rates.push_back(s.match_rate());
    }
    const ErrorStats& all = j < r.joint_names.size() ? r.reprojection.joints[j] : r.reprojection.all;
    medians.push_back(all.median_px);
    rates.push_back(all.match_rate());
    px.values.push_back(medians);
    rate.values.push_back(rates);
  }
  return SideBySide({DrawHeatTable(px), DrawHeatTable(rate)});
}

cv::Mat BonesPlot(const QualityReport& r) {
  const std::vector<const TrackReport*> people = PlotPeople(r, kPlotPeople);
  HeatTable cv_table = Table("Bone-length CV (std / mean, %) per person", "bone \\ person", 0.0, 0.10, 100.0, 1);
  HeatTable asym = Table("Left/right asymmetry (median |L-R| / mean, %)", "bone pair \\ person", 0.0, 0.10, 100.0, 1);
  for (const TrackReport* t : people) {
    const std::string label = "id " + std::to_string(t->id);
    cv_table.column_labels.push_back(label);
    asym.column_labels.push_back(label);
  }
  const TrackReport* any = r.people.empty() ? nullptr : &r.people.front();
  for (std::size_t b = 0; any && b < any->bones.size() + 2; ++b) {
    const std::size_t n = any->bones.size();
    cv_table.row_labels.push_back(b < n ? any->bones[b].name : b == n ? "median" : "median, no face");
    std::vector<double> row;
    for (const TrackReport* t : people)
      row.push_back(b < n ? t->bones[b].cv : b == n ? t->median_bone_cv : t->median_body_bone_cv);
    cv_table.values.push_back(row);
  }
  cv_table.summary_rows = 2;
  for (std::size_t p = 0; any && p <= any->symmetry.size(); ++p) {
    asym.row_labels.push_back(p < any->symmetry.size() ? WithoutSide(any->symmetry[p].left) : "median");
    std::vector<double> row;
    for (const TrackReport* t : people) row.push_back(p < t->symmetry.size() ? t->symmetry[p].asymmetry : t->median_asymmetry);
    asym.values.push_back(row);
  }
  return SideBySide({DrawHeatTable(cv_table), DrawHeatTable(asym)});
}

cv::Mat TimelinePlot(const QualityReport& r) {
  Timeline timeline;
  timeline.title = "Track timeline: " + std::to_string(r.people.size()) + " ids, a person in " +
                   Percent(r.person_fraction()) + " of " + std::to_string(r.frames) + " frames";
  timeline.axis_label = "frame";
  timeline.first = r.first_frame;
  timeline.last = r.last_frame;
  std::vector<const TrackReport*> shown = PlotPeople(r, kTimelineRows);
  if (shown.size() < kTimelineRows)  // short tracks too, when there is room
    for (const TrackReport& t : r.people)
      if (shown.size() < kTimelineRows && std::find(shown.begin(), shown.end(), &t) == shown.end()) shown.push_back(&t);
  std::sort(shown.begin(), shown.end(), [](const TrackReport* a, const TrackReport* b) { return a->id < b->id; });
  for (const TrackReport* t : shown) {
    TimelineRow row{"id " + std::to_string(t->id), {}, ""};
    for (const auto& [first, last] : t->runs) row.runs.emplace_back(first, last);
    row.note = std::to_string(t->frames) + " f (" + Percent(static_cast<double>(t->frames) / r.frames) + "), " +
               std::to_string(t->runs.size()) + (t->runs.size() == 1 ? " run" : " runs");
    timeline.rows.push_back(row);
  }
  if (r.people.size() > shown.size())
    timeline.title += " (" + std::to_string(r.people.size() - shown.size()) + " short ids not shown)";
  return DrawTimeline(timeline);
}

cv::Mat JitterPlot(const QualityReport& r) {
  BarChart chart;
  chart.title = r.fps > 0 ? "Jitter: mean joint acceleration (second differences)"
                          : "Jitter: unknown (no frame rate; give --fps)";
  chart.value_label = "mean acceleration (m/s^2)";
  chart.categories = r.joint_names;
  for (const TrackReport* t : PlotPeople(r, kPlotPeople)) {
    BarSeries series{"id " + std::to_string(t->id), {}};
    for (const JointMotion& m : t->joints) series.values.push_back(m.mean_acceleration);
    chart.series.push_back(series);
  }
  return DrawBarChart(chart);
}

}  // namespace

std::vector<QualityPlot> DrawQualityPlots(const QualityReport& report) {
  return {{"reprojection.png", ReprojectionPlot(report)},
          {"bones.png", BonesPlot(report)},
          {"timeline.png", TimelinePlot(report)},
          {"jitter.png", JitterPlot(report)}};
}

std::vector<std::string> WriteQualityPlots(const QualityReport& report, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  std::vector<std::string> paths;
  for (const QualityPlot& plot : DrawQualityPlots(report)) {
    const std::string path = (std::filesystem::path(dir) / plot.file_name).string();
    bool written = false;
    try {
      written = cv::imwrite(path, plot.image);
    } catch (const cv::Exception& e) {
      throw IoError(path + ": cannot write the plot: " + e.what());
    }
    if (!written) throw IoError(path + ": cannot write the plot (check the folder exists and is writable)");
    paths.push_back(path);
  }
  return paths;
}

}  // namespace tcap::quality

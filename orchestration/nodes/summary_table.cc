#include "orchestration/nodes/summary_table.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <stdexcept>
#include <type_traits>

namespace tcap {
namespace {

std::string Printed(const SummaryFigure& figure) {
  return std::visit(
      [&](const auto& v) -> std::string {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, double>) return fmt::format("{:.{}f}", v, figure.decimals);
        else if constexpr (std::is_same_v<T, bool>) return v ? "yes" : "no";
        else return fmt::format("{}", v);
      },
      figure.value);
}

/// Adds `figures` to the JSON object `json` (key -> value).
void AddFigures(const std::vector<SummaryFigure>& figures, nlohmann::json* json) {
  for (const SummaryFigure& figure : figures)
    (*json)[figure.key] = std::visit([](const auto& v) { return nlohmann::json(v); }, figure.value);
}

}  // namespace

nlohmann::json SummaryJson(const SummaryTable& table) {
  nlohmann::json json = nlohmann::json::object();
  for (const SummaryLine& line : table) AddFigures(line.figures, &json);
  return json;
}

void PrintSummary(const SummaryTable& table, const std::string& prefix, std::ostream& out) {
  for (const SummaryLine& line : table) {
    if (!line.printed) continue;
    std::string text = prefix + ": " + line.title + ":";
    for (size_t i = 0; i < line.figures.size(); ++i)
      text += (i ? ", " : " ") + line.figures[i].key + " " + Printed(line.figures[i]);
    out << text << "\n";
  }
}

nlohmann::json SummaryRowsJson(const SummaryRows& rows) {
  nlohmann::json json = nlohmann::json::array();
  for (const auto& row : rows) {
    nlohmann::json object = nlohmann::json::object();
    AddFigures(row, &object);
    json.push_back(std::move(object));
  }
  return json;
}

void PrintSummaryRows(const SummaryRows& rows, std::ostream& out) {
  if (rows.empty()) return;
  std::vector<size_t> widths;
  for (const SummaryFigure& figure : rows.front()) widths.push_back(std::max<size_t>(figure.key.size(), 9));
  // The first column (names) left-aligned, the figures right-aligned.
  const auto cell = [&](size_t c, const std::string& text) {
    return c == 0 ? fmt::format("{:<{}}", text, widths[c]) : fmt::format(" {:>{}}", text, widths[c]);
  };
  for (size_t c = 0; c < widths.size(); ++c) out << cell(c, rows.front()[c].key);
  out << "\n";
  for (const auto& row : rows) {
    for (size_t c = 0; c < row.size() && c < widths.size(); ++c) out << cell(c, Printed(row[c]));
    out << "\n";
  }
}

void WriteNodeSummary(const std::string& path, const nlohmann::json& summary) {
  if (path.empty()) return;
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write the summary to " + path);
  out << summary.dump(2) << "\n";
}

}  // namespace tcap

#pragma once
/// @file A node's run summary as one table that both the printed end-of-run lines and the
/// summary JSON are made from, so the two cannot disagree.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <variant>
#include <vector>

namespace tcap {

/// One figure of a run summary: its JSON key (also its printed name) and its value;
/// doubles print with `decimals` decimals.
struct SummaryFigure {
  SummaryFigure(std::string key, int64_t value) : key(std::move(key)), value(value) {}
  SummaryFigure(std::string key, int value) : key(std::move(key)), value(int64_t{value}) {}
  SummaryFigure(std::string key, double value, int decimals = 3)
      : key(std::move(key)), value(value), decimals(decimals) {}
  SummaryFigure(std::string key, bool value) : key(std::move(key)), value(value) {}
  SummaryFigure(std::string key, std::string value) : key(std::move(key)), value(std::move(value)) {}
  SummaryFigure(std::string key, const char* value) : key(std::move(key)), value(std::string(value)) {}

  std::string key;
  std::variant<int64_t, double, bool, std::string> value;
  int decimals = 3;
};

/// A printed line of a summary: its title and figures. A line that is not `printed` (its
/// feature was off) still gives its figures to the JSON.
struct SummaryLine {
  std::string title;
  bool printed = true;
  std::vector<SummaryFigure> figures;
};

/// A run summary, line by line.
using SummaryTable = std::vector<SummaryLine>;

/// Every figure of `table` as one JSON object (key -> value).
nlohmann::json SummaryJson(const SummaryTable& table);

/// Prints each printed line of `table` as "<prefix>: <title>: key value, key value, ...".
void PrintSummary(const SummaryTable& table, const std::string& prefix, std::ostream& out);

/// Rows of figures with the same keys (e.g. one per camera), printed as a fixed-width table
/// under a header of the keys and written to JSON as an array of objects.
using SummaryRows = std::vector<std::vector<SummaryFigure>>;

/// The rows as a JSON array of objects.
nlohmann::json SummaryRowsJson(const SummaryRows& rows);

/// Prints the rows under a header of the first row's keys (nothing when there is no row).
void PrintSummaryRows(const SummaryRows& rows, std::ostream& out);

/// Writes a node's run summary as JSON to `path` when one was asked for (empty: nothing).
/// @throws std::runtime_error when the file cannot be written.
void WriteNodeSummary(const std::string& path, const nlohmann::json& summary);

}  // namespace tcap

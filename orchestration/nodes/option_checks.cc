#include "orchestration/nodes/option_checks.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace tcap {
namespace {

/// The number in `text`, or nothing when it is not a number at all (CLI11 reports that).
/// strtod, unlike a stream, reads "nan" and "inf", as CLI11's conversion does.
std::optional<double> NumberOf(const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str()) return std::nullopt;
  return value;
}

std::string Bound(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

std::string RangeText(double lo, double hi) {
  if (std::isinf(lo) && std::isinf(hi)) return "a finite number";
  if (std::isinf(hi)) return "a finite number >= " + Bound(lo);
  if (std::isinf(lo)) return "a finite number <= " + Bound(hi);
  return "a finite number in [" + Bound(lo) + ", " + Bound(hi) + "]";
}

/// A validator passing finite numbers for which `inside` holds; `range` ("a finite number
/// ...") is its description and the message's end.
CLI::Validator FiniteValidator(std::function<bool(double)> inside, const std::string& range) {
  return CLI::Validator(
      [inside = std::move(inside), range](std::string& text) -> std::string {
        const std::optional<double> v = NumberOf(text);
        if (!v) return {};  // not a number: CLI11's conversion names it
        if (!std::isfinite(*v) || !inside(*v)) return "'" + text + "' is not " + range;
        return {};
      },
      range.substr(2));
}

}  // namespace

CLI::Validator FiniteRange(double lo, double hi) {
  return FiniteValidator([lo, hi](double v) { return v >= lo && v <= hi; }, RangeText(lo, hi));
}

CLI::Validator FiniteAbove(double lo) {
  return FiniteValidator([lo](double v) { return v > lo; }, "a finite number > " + Bound(lo));
}

void RefuseNonFiniteNumbers(CLI::App& app) {
  const double inf = std::numeric_limits<double>::infinity();
  for (CLI::Option* option : app.get_options())
    if (option->get_type_name() == "FLOAT") option->check(FiniteRange(-inf, inf));
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) RefuseNonFiniteNumbers(*sub);
}

void PrepareOutputFolder(const std::filesystem::path& folder, const std::string& flag) {
  namespace fs = std::filesystem;
  const std::string what = flag + " " + folder.string() + ": ";
  std::error_code ec;
  if (fs::exists(folder, ec) && !fs::is_directory(folder, ec))
    throw std::invalid_argument(what + "is a file, not a folder; give a folder (it is created when absent)");
  fs::create_directories(folder, ec);
  if (ec) throw std::invalid_argument(what + "cannot be created (" + ec.message() + "); give a writable folder");
  const fs::path probe = folder / ".tcap-write-probe";
  if (!std::ofstream(probe)) throw std::invalid_argument(what + "cannot be written; give a writable folder");
  fs::remove(probe, ec);
}

void CheckOutputFile(const std::filesystem::path& file, const std::string& flag) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(file, ec))
    throw std::invalid_argument(flag + " " + file.string() + ": is a folder; give a file name");
  const fs::path parent = file.has_parent_path() ? file.parent_path() : fs::path(".");
  PrepareOutputFolder(parent, flag + " (its folder)");
}

std::filesystem::path UnusedPath(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return path;
  for (int n = 1;; ++n) {
    std::filesystem::path candidate = path;
    candidate.replace_filename(path.stem().string() + "." + std::to_string(n) + path.extension().string());
    if (!std::filesystem::exists(candidate, ec)) return candidate;
  }
}

void RequireTwoCameras(const std::string& source, size_t cameras) {
  if (cameras < 2)
    throw std::invalid_argument(source + " holds " + std::to_string(cameras) + (cameras == 1 ? " camera" : " cameras") +
                                "; tcap needs at least 2 calibrated cameras that see the same people to triangulate them");
}

int RunGuarded(const std::string& program, const std::function<int()>& command, std::ostream& err) {
  try {
    return command();
  } catch (const std::exception& e) {
    err << program << ": error: " << e.what() << "\n";
    const bool bad_input = dynamic_cast<const std::invalid_argument*>(&e) || dynamic_cast<const std::out_of_range*>(&e) ||
                           dynamic_cast<const std::filesystem::filesystem_error*>(&e);
    return bad_input ? 2 : 1;
  }
}

}  // namespace tcap

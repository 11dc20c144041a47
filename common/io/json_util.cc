#include "common/io/json_util.h"

#include <cmath>
#include <fstream>
#include <iterator>
#include <set>

#include "common/io/io_error.h"

namespace tcap::detail {

nlohmann::json ParseJson(std::string_view text, const std::string& name) {
  // The keys of every object being parsed, innermost last (arrays hold no entry).
  std::vector<std::set<std::string>> keys;
  const auto check = [&](int depth, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    if ((event == Event::object_start || event == Event::array_start) && depth >= kMaxJsonDepth) {
      throw IoError(name + ": JSON nested deeper than " + std::to_string(kMaxJsonDepth) +
                    " arrays/objects (no tcap format nests so deep; is it the right file?)");
    }
    if (event == Event::object_start) keys.emplace_back();
    if (event == Event::object_end && !keys.empty()) keys.pop_back();
    if (event == Event::key && !keys.empty() && !keys.back().insert(parsed.get<std::string>()).second) {
      throw IoError(name + ": key \"" + parsed.get<std::string>() + "\" appears twice in one object (remove one)");
    }
    return true;
  };
  try {
    return nlohmann::json::parse(text.begin(), text.end(), check);
  } catch (const nlohmann::json::exception& e) {
    // nlohmann's message carries the line and column of the syntax error.
    throw IoError(name + ": invalid JSON: " + e.what());
  }
}

nlohmann::json LoadJsonFile(const std::string& path, std::uintmax_t max_bytes) {
  RequireRegularFile(path, max_bytes, "JSON file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path + ": cannot open the file for reading (does it exist?)");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw IoError(path + ": read error");
  return ParseJson(text, path);
}

std::string JsonPreview(const nlohmann::json& value) {
  constexpr size_t kMax = 40;
  std::string s = value.dump();
  if (s.size() > kMax) s = s.substr(0, kMax) + "...";
  const char* type = value.type_name();
  return s + " (" + type + ")";
}

double ReadNumber(const nlohmann::json& value, const std::string& path, const std::string& where) {
  if (!value.is_number()) throw IoError(path + ": " + where + ": expected a number, found " + JsonPreview(value));
  const double d = value.get<double>();
  if (!std::isfinite(d)) throw IoError(path + ": " + where + ": expected a finite number, found " + value.dump());
  return d;
}

long long ReadInteger(const nlohmann::json& value, const std::string& path, const std::string& where) {
  if (value.is_number_integer()) return value.get<long long>();
  if (value.is_number_float()) {
    const double d = value.get<double>();
    if (std::isfinite(d) && d == std::floor(d) && std::abs(d) < 1e15) return static_cast<long long>(d);
  }
  throw IoError(path + ": " + where + ": expected an integer, found " + JsonPreview(value));
}

std::vector<double> ReadNumberArray(const nlohmann::json& value, const std::string& path, const std::string& where,
                                    const std::vector<size_t>& allowed_sizes, const std::string& meaning) {
  std::string sizes;
  for (size_t i = 0; i < allowed_sizes.size(); ++i) {
    if (i > 0) sizes += i + 1 == allowed_sizes.size() ? " or " : ", ";
    sizes += std::to_string(allowed_sizes[i]);
  }
  if (!value.is_array()) {
    throw IoError(path + ": " + where + ": expected an array of " + sizes + " numbers (" + meaning + "), found " +
                  JsonPreview(value));
  }
  bool size_ok = false;
  for (size_t s : allowed_sizes) size_ok = size_ok || value.size() == s;
  if (!size_ok) {
    throw IoError(path + ": " + where + ": expected " + sizes + " numbers (" + meaning + "), found " +
                  std::to_string(value.size()));
  }
  std::vector<double> out;
  out.reserve(value.size());
  for (size_t i = 0; i < value.size(); ++i) out.push_back(ReadNumber(value[i], path, where + "[" + std::to_string(i) + "]"));
  return out;
}

}  // namespace tcap::detail

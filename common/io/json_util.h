#pragma once
/// @file Internal helper of common/io: loading JSON files and reading numeric fields with
/// IoError messages that name the file and the field.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace tcap::detail {

/// Parses a whole JSON file. @throws IoError naming the file (and nlohmann's line/column).
nlohmann::json LoadJsonFile(const std::string& path);

/// A short, one-line rendering of a JSON value for "found ..." in error messages.
std::string JsonPreview(const nlohmann::json& value);

/// Reads `value` as a flat array of finite numbers whose length is one of `allowed_sizes`.
/// `where` names the field in messages, e.g. `camera "0": field "K"`; `meaning` says what the
/// numbers are, for the user. @throws IoError "<path>: <where>: expected ..., found ...".
std::vector<double> ReadNumberArray(const nlohmann::json& value, const std::string& path, const std::string& where,
                                    const std::vector<size_t>& allowed_sizes, const std::string& meaning);

/// Reads `value` as a finite number. @throws IoError naming path and `where`.
double ReadNumber(const nlohmann::json& value, const std::string& path, const std::string& where);

/// Reads `value` as an integer (a JSON integer, or a float with an integral value).
/// @throws IoError naming path and `where`.
long long ReadInteger(const nlohmann::json& value, const std::string& path, const std::string& where);

}  // namespace tcap::detail

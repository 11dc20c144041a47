#pragma once
/// @file Internal helper of common/io: loading JSON files and reading numeric fields with
/// IoError messages that name the file and the field.

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "common/io/io_util.h"

namespace tcap::detail {

/// Deepest nesting of arrays and objects a JSON input may have. tcap's formats nest at most
/// 4 deep; the bound keeps every recursive walk of the value (dump, destruction, the
/// readers) far from the stack's end on hostile input.
inline constexpr int kMaxJsonDepth = 64;

/// Parses JSON text, refusing nesting deeper than kMaxJsonDepth and an object that repeats
/// a key (the JSON library would keep the last value silently). `name` names the input in
/// messages (a file path). @throws IoError naming `name` (and nlohmann's line/column).
nlohmann::json ParseJson(std::string_view text, const std::string& name);

/// Parses a whole JSON file with ParseJson's checks, after RequireRegularFile(path,
/// `max_bytes`). @throws IoError naming the file.
nlohmann::json LoadJsonFile(const std::string& path, std::uintmax_t max_bytes = kMaxJsonFileBytes);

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

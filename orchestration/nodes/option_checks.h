#pragma once
/// @file Checks of command-line values where they enter, shared by `tcap` and the node
/// executables: numbers within a stated range (never NaN or infinite), output paths
/// usable before any work starts, and one place that turns a command's exception into a
/// message and an exit code instead of an abort.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <string>

namespace tcap {

/// A finite number with lo <= value <= hi; the message states the range. Use
/// -infinity / +infinity for an open end (the value itself must still be finite).
CLI::Validator FiniteRange(double lo, double hi);
/// A finite number > lo (e.g. FiniteAbove(0) for rates and durations).
CLI::Validator FiniteAbove(double lo);

/// Adds a finiteness check to every floating-point option (CLI11 type FLOAT) of `app` and
/// of all its subcommands, so that `nan` or `inf` is refused by name for options without a
/// range of their own. Call after every option is added, before parsing.
void RefuseNonFiniteNumbers(CLI::App& app);

/// The folder an output flag names, ready before the run: created when absent.
/// @throws std::invalid_argument naming `flag` when the path is an existing file, cannot
/// be created, or cannot be written (a probe file is created and removed).
void PrepareOutputFolder(const std::filesystem::path& folder, const std::string& flag);
/// The file an output flag names: refused when it is a folder or when its folder cannot
/// be written (the folder is created when absent). An existing file is overwritten later.
/// @throws std::invalid_argument naming `flag`.
void CheckOutputFile(const std::filesystem::path& file, const std::string& flag);

/// `path` when nothing is there, else the first free "<stem>.<n><extension>" (n = 1, 2, ...):
/// a restarted node (or a second run) never truncates what an earlier one recorded.
std::filesystem::path UnusedPath(const std::filesystem::path& path);

/// Triangulation needs two views: a rig of fewer cameras, read from `source` (a file), is refused.
/// @throws std::invalid_argument naming `source` and the count.
void RequireTwoCameras(const std::string& source, size_t cameras);

/// Runs `command`; an exception it lets out is printed as "<program>: error: <what>" on
/// `err` and gives exit code 2 (invalid input: std::invalid_argument, std::out_of_range,
/// filesystem errors) or 1 (anything else), never an abort.
int RunGuarded(const std::string& program, const std::function<int()>& command, std::ostream& err);

}  // namespace tcap

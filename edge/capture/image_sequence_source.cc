#include "edge/capture/image_sequence_source.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <regex>
#include <stdexcept>

namespace tcap {
namespace {

namespace fs = std::filesystem;

bool IsImageFile(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const char* known : {".jpg", ".jpeg", ".png", ".bmp", ".tif", ".tiff", ".webp", ".ppm", ".pgm"}) {
    if (ext == known) return true;
  }
  return false;
}

std::string Format(const std::string& pattern, int number) {
  std::vector<char> buffer(pattern.size() + 32);
  std::snprintf(buffer.data(), buffer.size(), pattern.c_str(), number);
  return buffer.data();
}

}  // namespace

ImageSequenceSource::ImageSequenceSource(std::string folder_or_pattern) : name_("images " + folder_or_pattern) {
  if (folder_or_pattern.find('%') != std::string::npos) {
    ExpandPattern(folder_or_pattern);
  } else {
    ListFolder(folder_or_pattern);
  }
  const cv::Mat first = cv::imread(files_.front(), cv::IMREAD_COLOR);
  if (first.empty()) {
    throw std::runtime_error("ImageSequenceSource: the first image " + files_.front() +
                             " does not decode; check that it is an image file and not damaged");
  }
  size_ = first.size();
}

void ImageSequenceSource::ListFolder(const std::string& folder) {
  if (!fs::is_directory(folder)) {
    throw std::runtime_error("ImageSequenceSource: " + folder + (fs::exists(folder) ? " is not a folder" : " does not exist") +
                             "; give a folder of images, a pattern like frames/%06d.jpg, or a video file");
  }
  for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
    if (entry.is_regular_file() && IsImageFile(entry.path())) files_.push_back(entry.path().string());
  }
  if (files_.empty()) {
    throw std::runtime_error("ImageSequenceSource: folder " + folder +
                             " holds no images (.jpg, .jpeg, .png, .bmp, .tif, .tiff, .webp, .ppm, .pgm); check the path");
  }
  std::sort(files_.begin(), files_.end());
}

void ImageSequenceSource::ExpandPattern(const std::string& pattern) {
  static const std::regex kOneInteger(R"(^[^%]*%[0-9]*d[^%]*$)");
  if (!std::regex_match(pattern, kOneInteger)) {
    throw std::invalid_argument("ImageSequenceSource: pattern " + pattern +
                                " must hold exactly one integer conversion such as %d or %06d");
  }
  const fs::path folder = fs::path(pattern).parent_path();
  if (!folder.empty() && !fs::is_directory(folder)) {
    throw std::runtime_error("ImageSequenceSource: the folder " + folder.string() + " of pattern " + pattern +
                             " does not exist; check the path");
  }
  const int first = fs::exists(Format(pattern, 0)) ? 0 : 1;
  for (int number = first; fs::exists(Format(pattern, number)); ++number) files_.push_back(Format(pattern, number));
  if (files_.empty()) {
    throw std::runtime_error("ImageSequenceSource: no file matches " + pattern + " (looked for " + Format(pattern, 0) +
                             " and " + Format(pattern, 1) + "); check the pattern and the first frame's number");
  }
}

FrameRead ImageSequenceSource::Read(int index) {
  if (index < 0) throw std::invalid_argument("ImageSequenceSource::Read: negative frame index");
  if (index >= static_cast<int>(files_.size())) {
    return {FrameStatus::kEnded, {}, name_ + ": ended after " + std::to_string(files_.size()) + " frames"};
  }
  FrameRead out;
  out.image = cv::imread(files_[index], cv::IMREAD_COLOR);
  if (out.image.empty()) {
    return {FrameStatus::kFailed, {},
            name_ + ": frame " + std::to_string(index) + ", " + files_[index] + ", does not decode (damaged or not an image)"};
  }
  out.status = FrameStatus::kOk;
  return out;
}

}  // namespace tcap

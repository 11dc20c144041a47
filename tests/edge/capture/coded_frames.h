#pragma once
/// @file Test frames that carry their frame number and camera in their pixels, as two rows
/// of eight 16 x 16 black or white blocks (bits, most significant first), big enough to
/// survive JPEG; the rest is noise, so that compressed frames are not trivially small and a
/// truncated file loses whole frames. Plus writers of such videos and image folders.

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <string>

namespace tcap::testing_capture {

inline constexpr int kWidth = 160, kHeight = 120, kBlock = 16;

/// A frame showing `number` (0..255) and `camera` (0..255), of `size`.
inline cv::Mat CodedFrame(int number, int camera, cv::Size size = {kWidth, kHeight}) {
  cv::Mat frame(size, CV_8UC3);
  cv::RNG rng(static_cast<uint64_t>(number * 256 + camera + 1));
  rng.fill(frame, cv::RNG::UNIFORM, 0, 256);
  for (int bit = 0; bit < 8; ++bit) {
    const cv::Rect top(bit * kBlock, 0, kBlock, kBlock), bottom(bit * kBlock, kBlock, kBlock, kBlock);
    frame(top).setTo(cv::Scalar::all((number >> (7 - bit)) & 1 ? 255 : 0));
    frame(bottom).setTo(cv::Scalar::all((camera >> (7 - bit)) & 1 ? 255 : 0));
  }
  return frame;
}

/// The number (first) and camera (second) a coded frame shows, read from the blocks' centres.
inline std::pair<int, int> Decode(const cv::Mat& frame) {
  int number = 0, camera = 0;
  for (int bit = 0; bit < 8; ++bit) {
    const auto mean = [&](int row) {
      return cv::mean(frame(cv::Rect(bit * kBlock + 4, row * kBlock + 4, kBlock - 8, kBlock - 8)))[0];
    };
    number = number * 2 + (mean(0) > 128);
    camera = camera * 2 + (mean(1) > 128);
  }
  return {number, camera};
}

/// Writes frames 0 .. count-1 of `camera` as an MJPG AVI (OpenCV 4.6 on Debian writes
/// MJPG, XVID, mp4v and FFV1 through FFmpeg; MJPG is intra-only, so a frame lost to
/// damage does not spoil the next).
inline void WriteVideo(const std::string& path, int count, int camera, cv::Size size = {kWidth, kHeight}) {
  cv::VideoWriter writer(path, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25, size);
  ASSERT_TRUE(writer.isOpened()) << "cannot write " << path;
  for (int i = 0; i < count; ++i) writer.write(CodedFrame(i, camera, size));
}

/// Writes frames 0 .. count-1 of `camera` as `folder`/frame_<i, 3 digits>.png.
inline void WriteImages(const std::string& folder, int count, int camera) {
  for (int i = 0; i < count; ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "/frame_%03d.png", i);
    ASSERT_TRUE(cv::imwrite(folder + name, CodedFrame(i, camera)));
  }
}

}  // namespace tcap::testing_capture

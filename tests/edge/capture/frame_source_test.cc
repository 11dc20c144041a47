#include "edge/capture/frame_source.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "edge/capture/camera_device_source.h"
#include "tests/support/error_message.h"
#include "tests/support/io_test_util.h"
#include "tests/edge/capture/coded_frames.h"

namespace tcap {
namespace {

using ::testing::HasSubstr;

TEST(OpenFrameSource, PicksTheSourceTheInputNames) {
  testing_io::ScratchDir dir;
  testing_capture::WriteVideo(dir.Path("cam.avi"), 2, 0);
  testing_capture::WriteImages(dir.Path(""), 2, 0);
  EXPECT_EQ(OpenFrameSource(dir.Path("cam.avi"))->Name(), "video " + dir.Path("cam.avi"));
  EXPECT_EQ(OpenFrameSource(dir.Path("frame_%03d.png"))->Name(), "images " + dir.Path("frame_%03d.png"));
  EXPECT_EQ(OpenFrameSource(dir.Path(""))->FrameCount(), 2);  // the folder: its two PNGs
  EXPECT_THAT(testing::ErrorMessage<std::runtime_error>([&] { OpenFrameSource("97"); }), HasSubstr("camera device 97"));
}

TEST(CameraDeviceSource, ADeviceThatDoesNotOpenIsNamedWithWhatToCheck) {
  const std::string message = testing::ErrorMessage<std::runtime_error>([] { CameraDeviceSource c(98); });
  EXPECT_THAT(message, HasSubstr("/dev/video98"));
  EXPECT_THAT(message, HasSubstr("connected"));
  EXPECT_THROW(CameraDeviceSource(-1), std::runtime_error);
}

}  // namespace
}  // namespace tcap

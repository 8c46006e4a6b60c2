// Tests for render/image_io.cc and render/video_recorder.cc: files appear whole or not at all,
// and errors name the file.
#include "render/image_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "render/video_recorder.h"

namespace mend::render {
namespace {

std::filesystem::path TempDir() {
  auto dir = std::filesystem::temp_directory_path() /
             ("mend_image_io_test_" + std::to_string(static_cast<long>(getpid())));
  std::filesystem::create_directories(dir);
  return dir;
}

CameraImage Gradient(int width, int height) {
  CameraImage image;
  image.width = width;
  image.height = height;
  image.rgb.resize(width * height * 3);
  for (int i = 0; i < width * height; ++i) {
    image.rgb[3 * i] = static_cast<unsigned char>(i % width);  // red ramps left to right
    image.rgb[3 * i + 1] = 10;
    image.rgb[3 * i + 2] = 200;
  }
  return image;
}

TEST(ImageIoTest, PngRoundTripsInRgbOrderAndLeavesNoTemporaryFile) {
  const auto dir = TempDir();
  WritePngAtomic(dir / "a.png", Gradient(64, 8));
  const cv::Mat read = cv::imread((dir / "a.png").string());  // BGR
  ASSERT_EQ(read.cols, 64);
  EXPECT_EQ(read.at<cv::Vec3b>(3, 40)[2], 40);   // red
  EXPECT_EQ(read.at<cv::Vec3b>(3, 40)[0], 200);  // blue
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) files += entry.exists();
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(dir);
}

TEST(ImageIoTest, UnwritableDirectoryNamesTheFile) {
  try {
    WriteFileAtomic("/nonexistent-dir/x.html", "x");
    FAIL() << "no error";
  } catch (const WriteError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("cannot write /nonexistent-dir/x.html"));
  }
}

TEST(VideoRecorderTest, WritesAnMjpgAviAndRejectsAWrongFrameSize) {
  const auto dir = TempDir();
  {
    VideoRecorder video((dir / "v.avi").string(), 64, 8, 10);
    for (int i = 0; i < 5; ++i) video.AddFrame(Gradient(64, 8));
    EXPECT_EQ(video.frames(), 5);
    EXPECT_THROW(video.AddFrame(Gradient(32, 8)), WriteError);
  }
  EXPECT_GT(std::filesystem::file_size(dir / "v.avi"), 500u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace mend::render

#include "render/image_io.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace mend::render {

void WriteFileAtomic(const std::filesystem::path& path, const std::string& contents) {
  const std::filesystem::path temp =
      path.string() + ".tmp" + std::to_string(static_cast<long>(getpid()));
  FILE* file = std::fopen(temp.c_str(), "wb");
  if (file == nullptr) {
    throw WriteError("cannot write " + path.string() + ": " + std::strerror(errno));
  }
  const bool written = std::fwrite(contents.data(), 1, contents.size(), file) == contents.size();
  const bool closed = std::fclose(file) == 0;
  if (!written || !closed) {
    const int error = errno;
    std::remove(temp.c_str());
    throw WriteError("cannot write " + path.string() + ": " + std::strerror(error));
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    std::remove(temp.c_str());
    throw WriteError("cannot rename " + temp.string() + " to " + path.string() + ": " +
                     std::strerror(error));
  }
}

void WritePngAtomic(const std::filesystem::path& path, const CameraImage& image) {
  cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<unsigned char*>(image.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", bgr, png)) throw WriteError("cannot encode " + path.string());
  WriteFileAtomic(path, std::string(png.begin(), png.end()));
}

}  // namespace mend::render

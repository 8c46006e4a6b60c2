// Images and text on disk, written atomically: a temporary file in the same directory, then
// a rename, so a reader never sees half a file.
#ifndef MEND_RENDER_IMAGE_IO_H_
#define MEND_RENDER_IMAGE_IO_H_

#include <filesystem>
#include <stdexcept>
#include <string>

#include "render/camera_renderer.h"

namespace mend::render {

// A file could not be written; the message names it and says why.
class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes `contents` to `path` atomically. Throws WriteError.
void WriteFileAtomic(const std::filesystem::path& path, const std::string& contents);

// Encodes the RGB of `image` as PNG and writes it to `path` atomically. Throws WriteError.
void WritePngAtomic(const std::filesystem::path& path, const CameraImage& image);

}  // namespace mend::render

#endif  // MEND_RENDER_IMAGE_IO_H_

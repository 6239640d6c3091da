#pragma once
// Image dimensions from the file header (PNG IHDR, JPEG SOF), without decoding the pixels, so
// that every image of a drive can be checked against its camera's calibrated size.

#include <filesystem>

namespace landmarker {

struct ImageSize {
  int width = 0;   ///< [px]
  int height = 0;  ///< [px]
};

/// Reads the size of a PNG or JPEG file (other formats: decoded with OpenCV). Throws InputError
/// naming the file when it is unreadable or not an image.
ImageSize ReadImageSize(const std::filesystem::path& path);

}  // namespace landmarker

#include "landmarker/dataset/image_size.h"

#include "landmarker/core/error.h"

#include <opencv2/imgcodecs.hpp>

#include <array>
#include <cstdint>
#include <fstream>
#include <vector>

namespace landmarker {
namespace {

std::uint32_t BigEndian32(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         p[3];
}
int BigEndian16(const unsigned char* p) {
  return (p[0] << 8) | p[1];
}

ImageSize PngSize(std::ifstream& in, const std::filesystem::path& path) {
  std::array<unsigned char, 24> h{};
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(h.data()), h.size()))
    throw InputError(path.string(), "truncated PNG header");
  if (std::string(reinterpret_cast<char*>(h.data()) + 12, 4) != "IHDR") {
    throw InputError(path.string(), "PNG without an IHDR chunk");
  }
  return {static_cast<int>(BigEndian32(h.data() + 16)),
          static_cast<int>(BigEndian32(h.data() + 20))};
}

// Walks the JPEG marker segments up to the first start-of-frame; every step advances, and the
// walk stops at the end of the file.
ImageSize JpegSize(std::ifstream& in, const std::filesystem::path& path) {
  in.seekg(2);
  while (in) {
    int byte = in.get();
    if (byte != 0xFF) break;
    int marker = in.get();
    while (marker == 0xFF) marker = in.get();  // fill bytes
    if (marker == EOF) break;
    if (marker == 0xD8 || (marker >= 0xD0 && marker <= 0xD7) || marker == 0x01)
      continue;  // no length
    std::array<unsigned char, 2> len{};
    if (!in.read(reinterpret_cast<char*>(len.data()), 2)) break;
    const int length = BigEndian16(len.data());
    if (length < 2) break;
    const bool sof =
        marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (sof) {
      std::array<unsigned char, 5> f{};
      if (!in.read(reinterpret_cast<char*>(f.data()), 5)) break;
      return {BigEndian16(f.data() + 3), BigEndian16(f.data() + 1)};
    }
    in.seekg(length - 2, std::ios::cur);
  }
  throw InputError(path.string(), "JPEG without a readable frame header");
}

}  // namespace

ImageSize ReadImageSize(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot open image");
  std::array<unsigned char, 8> magic{};
  in.read(reinterpret_cast<char*>(magic.data()), magic.size());
  if (in.gcount() >= 8 && magic[0] == 0x89 && magic[1] == 'P' && magic[2] == 'N' &&
      magic[3] == 'G') {
    return PngSize(in, path);
  }
  if (in.gcount() >= 2 && magic[0] == 0xFF && magic[1] == 0xD8) return JpegSize(in, path);
  const cv::Mat image = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  if (image.empty()) throw InputError(path.string(), "not a readable image");
  return {image.cols, image.rows};
}

}  // namespace landmarker

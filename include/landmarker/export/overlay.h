#pragma once
// Overlay images for people checking labels at a glance: the camera image with translucent
// class-coloured instance masks, box outlines, "class #id distance" text, a legend with the
// class colours and counts, and optionally the projected map points coloured by depth (so a
// wrong calibration or pose shows as points that miss the edges they belong to). Also the RGB
// image type and PNG reading/writing (OpenCV stays inside the .cpp).

#include "landmarker/export/mask.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace landmarker {

/// An 8-bit RGB image, row-major, 3 bytes per pixel.
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;

  RgbImage() = default;
  RgbImage(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3, 0) {}
  std::uint8_t* at(int x, int y) { return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3; }
  const std::uint8_t* at(int x, int y) const {
    return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3;
  }
};

/// Reads any image OpenCV can decode (grey images become RGB); throws InputError naming the file.
RgbImage ReadRgbImage(const std::filesystem::path& path);
/// Writes a PNG atomically (zlib `compression` 0-9); throws IoError on failure.
void WritePng(const std::filesystem::path& path, const RgbImage& image, int compression = 3);

struct OverlayInstance {
  PixelBox box;                    ///< image coordinates
  const BinaryMask* mask = nullptr;  ///< box.w x box.h, pixel (0, 0) = image pixel (box.x, box.y)
  int class_index = 0;             ///< 0-based
  int landmark_id = 0;
  double distance_m = 0.0;
  bool truncated = false;
};

/// A projected map point: pixel position and camera depth [m].
struct OverlayPoint {
  float u = 0.0f;
  float v = 0.0f;
  float depth = 0.0f;
};

struct OverlayStyle {
  double mask_alpha = 0.45;        ///< opacity of the mask tint [0, 1]
  double max_depth_m = 50.0;       ///< depth at the far end of the point colour scale [m]
  std::string title;               ///< first legend line, e.g. "image_02 frame 12"
};

/// The colour of a class (a fixed palette, cycling after 10 classes).
std::array<std::uint8_t, 3> ClassColour(int class_index);

/// Draws, in order: the points (by depth, near = red, far = blue), the masks, the boxes with
/// their text, the legend.
void DrawOverlay(RgbImage& image, const std::vector<OverlayInstance>& instances,
                 const std::vector<std::string>& class_names, const std::vector<OverlayPoint>& points,
                 const OverlayStyle& style = {});

}  // namespace landmarker

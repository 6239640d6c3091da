#include "landmarker/export/overlay.h"

#include "landmarker/core/atomic_file.h"
#include "landmarker/core/error.h"
#include "landmarker/export/label_placement.h"

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace landmarker {
namespace {

// Wraps the RGB buffer without copying (OpenCV drawing works on any 3-channel order).
cv::Mat AsMat(RgbImage& image) { return cv::Mat(image.height, image.width, CV_8UC3, image.rgb.data()); }

cv::Scalar Colour(const std::array<std::uint8_t, 3>& c) { return cv::Scalar(c[0], c[1], c[2]); }

void DrawText(cv::Mat& mat, const std::string& text, cv::Point origin, const cv::Scalar& colour,
              double scale) {
  // A dark outline keeps the text readable on any background.
  cv::putText(mat, text, origin, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  cv::putText(mat, text, origin, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv::LINE_AA);
}

}  // namespace

RgbImage ReadRgbImage(const std::filesystem::path& path) {
  const cv::Mat bgr = cv::imread(path.string(), cv::IMREAD_COLOR);
  if (bgr.empty()) throw InputError(path.string(), "cannot read the image (missing or not an image)");
  RgbImage image(bgr.cols, bgr.rows);
  cv::Mat rgb = AsMat(image);
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return image;
}

void WritePng(const std::filesystem::path& path, const RgbImage& image, int compression) {
  RgbImage copy = image;
  cv::Mat bgr;
  cv::cvtColor(AsMat(copy), bgr, cv::COLOR_RGB2BGR);
  AtomicFile file(path);
  bool ok = false;
  try {
    ok = cv::imwrite(file.temp_path().string(), bgr, {cv::IMWRITE_PNG_COMPRESSION, compression});
  } catch (const cv::Exception& e) {
    throw IoError(path.string(), fmt::format("cannot write PNG: {}", e.what()));
  }
  if (!ok) throw IoError(path.string(), "cannot write PNG");
  file.Commit();
}

std::array<std::uint8_t, 3> ClassColour(int class_index) {
  static const std::array<std::array<std::uint8_t, 3>, 10> kPalette = {{
      {255, 56, 56},    // red
      {60, 220, 60},    // green
      {60, 140, 255},   // blue
      {255, 200, 30},   // yellow
      {220, 60, 255},   // magenta
      {30, 230, 230},   // cyan
      {255, 140, 40},   // orange
      {160, 255, 120},  // light green
      {140, 100, 255},  // violet
      {255, 120, 180},  // pink
  }};
  const int n = static_cast<int>(kPalette.size());
  return kPalette[static_cast<std::size_t>(((class_index % n) + n) % n)];
}

void DrawOverlay(RgbImage& image, const std::vector<OverlayInstance>& instances,
                 const std::vector<std::string>& class_names, const std::vector<OverlayPoint>& points,
                 const OverlayStyle& style) {
  if (image.width <= 0 || image.height <= 0) return;
  cv::Mat mat = AsMat(image);

  // Map points, near = red ... far = blue (turbo colour map, reversed).
  if (!points.empty()) {
    cv::Mat lut(1, 256, CV_8UC1);
    for (int i = 0; i < 256; ++i) lut.at<std::uint8_t>(0, i) = static_cast<std::uint8_t>(255 - i);
    cv::Mat turbo;
    cv::applyColorMap(lut, turbo, cv::COLORMAP_TURBO);  // BGR
    for (const auto& p : points) {
      const int x = static_cast<int>(std::lround(p.u)), y = static_cast<int>(std::lround(p.v));
      if (x < 0 || y < 0 || x >= image.width || y >= image.height) continue;
      const int k = std::clamp(static_cast<int>(255.0 * p.depth / style.max_depth_m), 0, 255);
      const cv::Vec3b c = turbo.at<cv::Vec3b>(0, k);
      std::uint8_t* px = image.at(x, y);
      px[0] = c[2];
      px[1] = c[1];
      px[2] = c[0];
    }
  }

  // Masks: blend the class colour in.
  const double a = std::clamp(style.mask_alpha, 0.0, 1.0);
  for (const auto& inst : instances) {
    if (!inst.mask) continue;
    const auto colour = ClassColour(inst.class_index);
    for (int y = 0; y < inst.mask->height; ++y) {
      for (int x = 0; x < inst.mask->width; ++x) {
        if (!inst.mask->at(x, y)) continue;
        const int ix = inst.box.x + x, iy = inst.box.y + y;
        if (ix < 0 || iy < 0 || ix >= image.width || iy >= image.height) continue;
        std::uint8_t* px = image.at(ix, iy);
        for (int c = 0; c < 3; ++c) {
          px[c] = static_cast<std::uint8_t>(std::lround((1.0 - a) * px[c] + a * colour[static_cast<std::size_t>(c)]));
        }
      }
    }
  }

  // Boxes, then their text ("tree #12 8.4 m", "~" marks a truncated instance), placed so that
  // texts do not cover each other or the legend; the nearest instances choose first, and a
  // text moved off its box gets a thin line to it.
  const int line = 16, width = 190;
  const int lines = static_cast<int>(class_names.size()) + (style.title.empty() ? 0 : 1);
  const PixelBox legend{0, 0, std::min(width, image.width), std::min(lines * line + 8, image.height)};
  std::vector<int> counts(class_names.size(), 0);
  std::vector<std::string> texts;
  std::vector<int> baselines;
  for (const auto& inst : instances) {
    cv::rectangle(mat, cv::Rect(inst.box.x, inst.box.y, inst.box.w, inst.box.h),
                  Colour(ClassColour(inst.class_index)), 1);
    const std::string name = inst.class_index >= 0 && inst.class_index < static_cast<int>(class_names.size())
                                 ? class_names[static_cast<std::size_t>(inst.class_index)]
                                 : "?";
    if (inst.class_index >= 0 && inst.class_index < static_cast<int>(counts.size())) {
      ++counts[static_cast<std::size_t>(inst.class_index)];
    }
    texts.push_back(fmt::format("{} #{} {:.1f} m{}", name, inst.landmark_id, inst.distance_m,
                                inst.truncated ? " ~" : ""));
  }
  std::vector<std::size_t> order(instances.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return instances[a].distance_m < instances[b].distance_m;
  });
  std::vector<LabelRequest> requests;
  for (std::size_t i : order) {
    int baseline = 0;
    const cv::Size size = cv::getTextSize(texts[i], cv::FONT_HERSHEY_SIMPLEX, 0.4, 3, &baseline);
    requests.push_back({instances[i].box, size.width, size.height + baseline});
    baselines.push_back(baseline);
  }
  const std::vector<PixelBox> spots = PlaceLabels(requests, image.width, image.height, {legend});
  for (std::size_t k = 0; k < order.size(); ++k) {
    const OverlayInstance& inst = instances[order[k]];
    const PixelBox& t = spots[k];
    const auto colour = Colour(ClassColour(inst.class_index));
    const bool above = t.y + t.h <= inst.box.y;
    const int gap = above ? inst.box.y - (t.y + t.h) : t.y - (inst.box.y + inst.box.h);
    if (gap > 3) {
      const int tx = std::clamp(inst.box.x, t.x, t.x + t.w - 1);
      cv::line(mat, cv::Point(tx, above ? t.y + t.h : t.y),
               cv::Point(inst.box.x, above ? inst.box.y : inst.box.y + inst.box.h), colour, 1);
    }
    DrawText(mat, texts[order[k]], cv::Point(t.x, t.y + t.h - baselines[k]), colour, 0.4);
  }

  // Legend: title, then one swatch + "name (count)" per class.
  cv::Mat region = mat(cv::Rect(legend.x, legend.y, legend.w, legend.h));
  region *= 0.4;
  int y = line;
  if (!style.title.empty()) {
    DrawText(mat, style.title, cv::Point(6, y), cv::Scalar(255, 255, 255), 0.42);
    y += line;
  }
  for (std::size_t c = 0; c < class_names.size(); ++c) {
    const auto colour = Colour(ClassColour(static_cast<int>(c)));
    cv::rectangle(mat, cv::Rect(6, y - 10, 12, 10), colour, cv::FILLED);
    DrawText(mat, fmt::format("{} ({})", class_names[c], counts[c]), cv::Point(24, y), cv::Scalar(255, 255, 255), 0.42);
    y += line;
  }
}

}  // namespace landmarker

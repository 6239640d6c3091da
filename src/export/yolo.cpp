#include "landmarker/export/yolo.h"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

namespace landmarker {

std::vector<double> JoinPolygons(const Polygons& polygons) {
  std::vector<double> joined;
  for (const auto& polygon : polygons) {
    const std::size_t n = polygon.size() / 2;
    if (n == 0) continue;
    if (joined.empty()) {
      joined = polygon;
      continue;
    }
    // The nearest pair of vertices (joined[i], polygon[j]) carries the bridge.
    std::size_t best_i = 0, best_j = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < joined.size() / 2; ++i) {
      for (std::size_t j = 0; j < n; ++j) {
        const double dx = joined[2 * i] - polygon[2 * j], dy = joined[2 * i + 1] - polygon[2 * j + 1];
        const double d = dx * dx + dy * dy;
        if (d < best) {
          best = d;
          best_i = i;
          best_j = j;
        }
      }
    }
    // ..., joined[i], polygon[j], polygon[j+1], ..., polygon[j-1], polygon[j], joined[i], ...
    std::vector<double> loop;
    loop.reserve(2 * (n + 2));
    for (std::size_t k = 0; k <= n; ++k) {
      const std::size_t j = (best_j + k) % n;
      loop.push_back(polygon[2 * j]);
      loop.push_back(polygon[2 * j + 1]);
    }
    loop.push_back(joined[2 * best_i]);
    loop.push_back(joined[2 * best_i + 1]);
    joined.insert(joined.begin() + static_cast<std::ptrdiff_t>(2 * best_i + 2), loop.begin(), loop.end());
  }
  return joined;
}

std::string YoloSegmentLine(int class_index, const Polygons& polygons, int width, int height) {
  const std::vector<double> outline = JoinPolygons(polygons);
  std::string line = fmt::format("{}", class_index);
  for (std::size_t k = 0; k + 1 < outline.size(); k += 2) {
    const double x = std::clamp(outline[k] / width, 0.0, 1.0);
    const double y = std::clamp(outline[k + 1] / height, 0.0, 1.0);
    line += fmt::format(" {:.6f} {:.6f}", x, y);
  }
  return line;
}

std::string YoloDataYaml(const std::filesystem::path& root, const std::vector<std::string>& image_dirs,
                         const std::vector<std::string>& class_names) {
  std::string yaml = "# Ultralytics YOLO segmentation dataset written by landmarker.\n";
  yaml += "# Images are links to the drive's images; labels/ mirrors images/.\n";
  yaml += fmt::format("path: \"{}\"\n", root.string());
  auto list = [&](const char* key) {
    yaml += fmt::format("{}:\n", key);
    for (const auto& d : image_dirs) yaml += fmt::format("  - \"{}\"\n", d);
  };
  list("train");
  list("val");
  yaml += "names:\n";
  for (std::size_t i = 0; i < class_names.size(); ++i) {
    yaml += fmt::format("  {}: \"{}\"\n", i, class_names[i]);
  }
  return yaml;
}

}  // namespace landmarker

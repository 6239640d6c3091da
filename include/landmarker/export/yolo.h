#pragma once
// Ultralytics YOLO segmentation labels: one text file per image, one line per instance,
// "class x1 y1 x2 y2 ..." with 0-based class ids and vertex coordinates normalised by the image
// width and height (vertices on pixel corners, as MaskToPolygons makes them). An instance made
// of several polygons (pieces separated by an occluder) becomes one polygon joined by zero-width
// out-and-back bridges between nearest vertices, the way Ultralytics' own COCO converter merges
// segments; under the even-odd rule the bridges add no area. Plus the dataset's data.yaml.

#include "landmarker/export/polygon.h"

#include <filesystem>
#include <string>
#include <vector>

namespace landmarker {

/// The polygons joined into one flat [x1, y1, x2, y2, ...] outline (empty if none).
std::vector<double> JoinPolygons(const Polygons& polygons);

/// One label line (no trailing newline) for an instance of class `class_index` (0-based) in an
/// image of width x height px; coordinates with 6 decimals, clamped to [0, 1].
std::string YoloSegmentLine(int class_index, const Polygons& polygons, int width, int height);

/// data.yaml: `path` (the dataset root), train and val image folders relative to it, and the
/// class names by 0-based id.
std::string YoloDataYaml(const std::filesystem::path& root, const std::vector<std::string>& image_dirs,
                         const std::vector<std::string>& class_names);

}  // namespace landmarker

#pragma once
// The `labels` configuration section: what `landmarker label` writes (mask encoding, YOLO,
// overlays) and the class list that fixes category ids.

#include "landmarker/config/fields.h"

#include <string>
#include <vector>

namespace landmarker {

struct LabelOptions {
  static constexpr const char* kSectionDoc =
      "what 'label' writes: COCO mask encoding, YOLO labels, overlays, the class order. Keep\n"
      "classes fixed across runs so category ids stay the same; turn overlays off for large\n"
      "batches (PNG encoding dominates the run time) and overlay_points on to check calibration.";
  /// COCO segmentation: "polygon" (portable: CVAT, Label Studio, MMDetection) or "rle"
  /// (compressed, pycocotools-exact).
  std::string mask_format = "polygon";
  /// Also write Ultralytics YOLO segmentation labels (yolo/labels/<camera>/*.txt + data.yaml).
  bool yolo = false;
  /// Write overlay images (overlays/<camera>/*.png).
  bool overlays = true;
  /// Overlays also show the projected map points coloured by depth (a calibration check).
  bool overlay_points = false;
  /// Opacity of the mask tint in overlays [0-1].
  double overlay_alpha = 0.45;
  /// Depth at the far (blue) end of the overlay point colours [m].
  double overlay_max_depth_m = 50.0;
  /// zlib level of overlay PNGs (higher = smaller, slower) [0-9].
  int png_compression = 3;
  /// Landmark classes in category order (COCO id = position + 1, YOLO id = position); classes
  /// found in the landmarks but missing here are appended in alphabetical order.
  std::vector<std::string> classes = {"pole", "tree"};
  /// Camera streams to label; empty = every camera of the drive.
  std::vector<std::string> cameras;

  void Visit(FieldVisitor& v) {
    v.Field("mask_format", mask_format, "COCO masks: polygon (portable) or rle (compressed)",
            {"polygon", "rle"});
    v.Field("yolo", yolo, "also write Ultralytics YOLO segmentation labels and data.yaml");
    v.Field("overlays", overlays, "write overlay PNGs (image + masks + boxes + legend)");
    v.Field("overlay_points", overlay_points,
            "overlays also show the projected map coloured by depth (calibration check)");
    v.Field("overlay_alpha", overlay_alpha, "opacity of the mask tint in overlays [0-1]", kUnit);
    v.Field("overlay_max_depth_m", overlay_max_depth_m,
            "depth at the far end of the overlay point colours [m]", Bounds{1.0, 1e4});
    v.Field("png_compression", png_compression, "zlib level of overlay PNGs [0-9]", Bounds{0, 9});
    v.Field("classes", classes,
            "landmark classes in category order (COCO id = position + 1, YOLO id = position); "
            "others found in the landmarks are appended alphabetically");
    v.Field("cameras", cameras, "camera streams to label; [] = every camera of the drive");
  }
};

}  // namespace landmarker

#pragma once
// Overlay images of any COCO instance-segmentation file (ours, the simulator's ground truth, a
// merged dataset, someone else's): each image with its decoded masks, boxes and class names, so
// a person can check a dataset by eye without the pipeline that made it.

#include "landmarker/export/coco.h"

#include <filesystem>
#include <string>
#include <vector>

namespace landmarker {

struct CocoOverlayOptions {
  /// Folder the images' file_name is relative to; empty = the file's info.image_root.
  std::filesystem::path image_root;
  /// Only images whose file_name contains this text (empty = all).
  std::string filter;
  /// At most this many images (0 = all), in file order.
  int max_images = 0;
};

struct CocoOverlayResult {
  int written = 0;
  std::vector<std::string> missing_images;  ///< file_name of images that could not be read
};

/// Writes `output/<file_name with '/' replaced by '_'>.png` for the selected images. An image
/// file that cannot be read is listed and skipped; writing failures throw IoError.
CocoOverlayResult WriteCocoOverlays(const CocoDataset& coco, const std::filesystem::path& output,
                                    const CocoOverlayOptions& options = {});

}  // namespace landmarker

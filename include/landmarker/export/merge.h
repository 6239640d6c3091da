#pragma once
// Merging COCO datasets from many runs into one: images and annotations get new unique ids,
// categories are merged by name (trainers match classes by name), and image paths are rewritten
// relative to one common root.

#include "landmarker/export/coco.h"

#include <filesystem>
#include <string>
#include <vector>

namespace landmarker {

struct CocoSource {
  std::filesystem::path path;  ///< where the dataset was read from (its image_root is relative to it)
  CocoDataset dataset;
};

struct MergeResult {
  CocoDataset dataset;                 ///< image_root is relative to the output file's folder
  std::filesystem::path common_root;   ///< absolute folder all file_names are relative to
};

/// Merges `sources` for writing to `output_path`. Throws InputError naming the files when they
/// are inconsistent: the same image in two inputs, an image whose size differs between them, or a
/// category id used with two names inside one input.
MergeResult MergeCoco(const std::vector<CocoSource>& sources, const std::filesystem::path& output_path);

/// Absolute path of an image of a dataset read from `coco_path`.
std::filesystem::path ResolveImagePath(const std::filesystem::path& coco_path, const CocoDataset& dataset,
                                       const CocoImage& image);

}  // namespace landmarker

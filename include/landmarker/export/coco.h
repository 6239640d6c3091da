#pragma once
// A COCO instance-segmentation dataset in memory, its JSON form, and reading it back. Ids are
// 1-based (COCOeval treats id 0 as unmatched), `info` and `licenses` are always written
// (pycocotools' loadRes needs `info`), bbox is [x, y, w, h] and area is the mask pixel count.

#include "landmarker/export/polygon.h"
#include "landmarker/export/rle.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace landmarker {

struct CocoCategory {
  int id = 0;                   ///< >= 1
  std::string name;
  std::string supercategory = "landmark";
};

struct CocoImage {
  std::int64_t id = 0;          ///< >= 1, unique in the dataset
  std::string file_name;        ///< relative to the dataset's image root
  int width = 0;
  int height = 0;
  // landmarker's extra keys (ignored by other readers):
  std::string sequence;         ///< drive name
  int frame = -1;               ///< frame index in the drive
  std::string camera;           ///< camera stream name
  std::int64_t timestamp_ns = 0;
};

struct CocoAnnotation {
  std::int64_t id = 0;          ///< >= 1, unique in the dataset
  std::int64_t image_id = 0;
  int category_id = 0;
  PixelBox bbox;
  std::int64_t area = 0;        ///< mask pixels
  int iscrowd = 0;
  /// Exactly one of the two is used: polygons (default, most portable) or a compressed RLE.
  Polygons polygons;
  std::optional<Rle> rle;
  // landmarker's extra keys:
  int landmark_id = 0;
  double score = 1.0;
  double distance_m = 0.0;
  double visible_fraction = 1.0;
  bool truncated = false;
  /// Whether the LiDAR saw the landmark's top (else the mask ends where the scans stopped and
  /// the object goes on above it); written only when known.
  std::optional<bool> top_seen;
};

struct CocoDataset {
  std::string description = "landmarker dataset";
  std::string version = "1.0";
  std::string date_created;     ///< ISO date; empty = leave out (keeps outputs reproducible)
  std::string image_root;       ///< where file_name is relative to (documented in info)
  std::vector<CocoCategory> categories;
  std::vector<CocoImage> images;
  std::vector<CocoAnnotation> annotations;
};

/// How an annotation's mask is stored.
enum class MaskFormat { kPolygon, kRle };

/// Fills bbox, area and the segmentation of `annotation` from `mask`.
void SetAnnotationMask(CocoAnnotation& annotation, const BinaryMask& mask, MaskFormat format);

std::string CocoToJson(const CocoDataset& dataset);
/// Writes atomically.
void WriteCoco(const std::filesystem::path& path, const CocoDataset& dataset);
/// Reads a COCO file (ours or anyone's); throws InputError naming the file and the problem.
CocoDataset ReadCoco(const std::filesystem::path& path);
CocoDataset ParseCoco(const std::string& text, const std::string& source);
/// The mask of an annotation (decoding polygons or RLE) for an image of the given size.
BinaryMask AnnotationMask(const CocoAnnotation& annotation, int width, int height);

}  // namespace landmarker

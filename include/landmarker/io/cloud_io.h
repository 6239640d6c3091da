#pragma once
// Reading and writing point-cloud files: PCD (ascii, binary, binary_compressed), PLY (ascii,
// binary little/big endian), KITTI .bin (float32 x y z reflectance), ASCII XYZ[I] text and LAS
// 1.2-1.4 (point formats 0-3, 6-8). LAZ is refused with a hint to decompress it. Readers drop
// NaN/Inf points (counted), shift large coordinates to a local double-precision origin, and throw
// InputError naming the file and the problem for anything malformed.

#include "landmarker/config/fields.h"
#include "landmarker/core/point_cloud.h"

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace landmarker {

enum class CloudFormat { kPcd, kPly, kKittiBin, kXyzText, kLas, kLaz };

/// "pcd", "ply", "bin", "xyz", "las", "laz".
std::string FormatName(CloudFormat format);

struct CloudReadOptions {
  /// "auto" picks the reader from the extension (and the file's magic bytes).
  std::string format = "auto";
  /// Shift to a local origin when any |coordinate| exceeds this [m]; float32 keeps about 1 mm
  /// steps up to 10 km and loses centimetres beyond ~130 km.
  double shift_threshold = 10000.0;

  void Visit(FieldVisitor& v) {
    v.Field("format", format, "cloud file format; auto = by extension and magic bytes",
            {"auto", "pcd", "ply", "bin", "xyz", "las"});
    v.Field("shift_threshold", shift_threshold,
            "shift points to a local double-precision origin when |coordinate| exceeds this [m]",
            Bounds{1.0, 1e9});
  }
};

/// One field as stored in the file.
struct FileField {
  std::string name;
  char type = 'F';        ///< 'F' float, 'U' unsigned, 'I' signed (PCD convention)
  int size = 4;           ///< bytes per element
  int count = 1;          ///< elements per point
};

struct CloudReadResult {
  PointCloud cloud;                    ///< valid points only, shifted by cloud.origin
  CloudFormat format = CloudFormat::kPcd;
  std::string encoding;                ///< e.g. "binary_compressed", "ascii", "binary_little_endian"
  std::vector<FileField> fields;       ///< the file's own field layout
  std::uint64_t points_in_file = 0;    ///< as stored (header count, or size / record size)
  std::uint64_t invalid_points = 0;    ///< NaN/Inf points dropped
  bool shifted = false;                ///< origin was set because coordinates were large
};

/// Reads any supported file; throws InputError("PATH: problem") on bad input.
CloudReadResult ReadCloudFile(const std::filesystem::path& path,
                              const CloudReadOptions& options = {});
/// ReadCloudFile(...).cloud, logging the number of dropped invalid points.
PointCloud ReadCloud(const std::filesystem::path& path, const CloudReadOptions& options = {});

struct CloudWriteOptions {
  /// PCD encoding: "binary" or "binary_compressed" ("ascii" for debugging).
  std::string pcd_encoding = "binary";
};

/// Writes .pcd, .ply (binary little endian) or .bin by extension, atomically. Channels in use
/// become fields; a non-zero origin is stored in a header comment and restored on reading.
void WriteCloud(const std::filesystem::path& path, const PointCloud& cloud,
                const CloudWriteOptions& options = {});

}  // namespace landmarker

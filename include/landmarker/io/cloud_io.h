#pragma once
// Reading and writing point-cloud files: PCD (ascii, binary, binary_compressed), PLY (ascii,
// binary little/big endian), KITTI .bin (float32 x y z reflectance; nuScenes `*.pcd.bin` with
// a fifth float, the ring), ASCII XYZ[I] text and LAS 1.0-1.4 (point formats 0-10, waveforms
// ignored). LAZ is refused with a hint to decompress it. Readers drop NaN/Inf points (counted),
// shift large coordinates to a local double-precision origin, and throw InputError naming the
// file and the problem for anything malformed. Writers produce PCD, PLY and KITTI .bin through
// AtomicFile and store a non-zero origin in a header comment that the readers restore.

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
  /// "auto" picks the reader from the file's magic bytes ("ply", "LASF", a PCD header) and
  /// otherwise from the extension (.pcd .ply .bin .xyz/.xyzi/.txt/.csv/.asc .las .laz).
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
  char type = 'F';    ///< 'F' float, 'U' unsigned, 'I' signed (PCD convention)
  int size = 4;       ///< bytes per element
  int count = 1;      ///< elements per point (PLY list properties: 0, see `list`)
  bool list = false;  ///< a PLY list property (skipped; `type`/`size` are the item type)
};

struct CloudReadResult {
  PointCloud cloud;  ///< valid points only, world = cloud.origin + point
  CloudFormat format = CloudFormat::kPcd;
  std::string encoding;              ///< e.g. "binary_compressed", "ascii", "binary_little_endian"
  std::vector<FileField> fields;     ///< the file's own field layout
  std::uint64_t points_in_file = 0;  ///< as stored (header count, or size / record size)
  std::uint64_t invalid_points = 0;  ///< NaN/Inf points dropped
  std::uint64_t width = 0;           ///< PCD WIDTH (points_in_file for other formats)
  std::uint64_t height = 1;          ///< PCD HEIGHT (> 1: an organised cloud, read row-major)
  bool shifted = false;              ///< this read moved the origin because coordinates were large
  Eigen::Vector3d bounds_min = Eigen::Vector3d::Zero();  ///< world, valid points (0 if none) [m]
  Eigen::Vector3d bounds_max = Eigen::Vector3d::Zero();  ///< world, valid points (0 if none) [m]
};

/// Reads any supported file; throws InputError("PATH: problem") on bad input. A file with zero
/// points is valid here (the result is empty); commands that need points must check.
CloudReadResult ReadCloudFile(const std::filesystem::path& path,
                              const CloudReadOptions& options = {});
/// ReadCloudFile(...).cloud.
PointCloud ReadCloud(const std::filesystem::path& path, const CloudReadOptions& options = {});

struct CloudWriteOptions {
  /// PCD encoding: "binary", "binary_compressed" or "ascii" (slow, for debugging).
  std::string pcd_encoding = "binary";

  void Visit(FieldVisitor& v) {
    v.Field("pcd_encoding", pcd_encoding, "encoding of written .pcd files",
            {"binary", "binary_compressed", "ascii"});
  }
};

/// Writes .pcd, .ply (binary little endian) or .bin (KITTI float32 x y z intensity; a name
/// ending in .pcd.bin gets nuScenes' fifth float, the ring) by extension, atomically. Every
/// channel in use becomes a field (extra channels by their names); a non-zero origin is stored
/// in a header comment and restored on reading (.bin has no header: it gets world coordinates
/// in float32, with a warning). Throws IoError when writing fails, UsageError for an unknown
/// extension.
void WriteCloud(const std::filesystem::path& path, const PointCloud& cloud,
                const CloudWriteOptions& options = {});

}  // namespace landmarker

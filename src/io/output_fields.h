#pragma once
// What a writer stores for a PointCloud: one typed field per channel in use (x y z, intensity,
// time as double, ring, label, rgb, source, extras by their names), each a strided view of the
// cloud's own arrays, so the format writers only arrange bytes. Extra names are made unique and
// kept clear of the names the readers map to channels, so a written file reads back the same.

#include "io/columns.h"
#include "landmarker/core/point_cloud.h"

#include <iosfwd>
#include <string>
#include <vector>

namespace landmarker::io_detail {

struct OutField {
  std::string name;
  Scalar type;
  const std::uint8_t* src;  ///< value of point 0 (native byte order)
  std::size_t stride;       ///< bytes between points in the source array
  std::size_t size() const { return static_cast<std::size_t>(ScalarSize(type)); }
};

enum class ColourStyle {
  kPacked,      ///< one "rgb" U4 field 0x00RRGGBB (what PCL 1.13 writes)
  kComponents,  ///< "red" "green" "blue" uchar (PLY's convention)
};

struct OutputFields {
  std::vector<OutField> fields;
  std::size_t record_size = 0;
  std::vector<std::uint8_t> components[3];  ///< storage for kComponents colours
};

/// The fields for `cloud` (its channels must be consistent).
OutputFields BuildOutputFields(const PointCloud& cloud, ColourStyle colour);

/// Writes `n` packed little-endian records (fields in order), chunk by chunk.
void WriteRecords(std::ostream& out, const OutputFields& f, std::size_t n);

/// "X Y Z" with the shortest decimal spelling that reads back to the same doubles.
std::string FormatOrigin(const Eigen::Vector3d& origin);

}  // namespace landmarker::io_detail

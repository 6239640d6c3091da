#pragma once
// The one representation every reader produces: a number of points and, per stored scalar, a
// typed strided column over bytes in memory (the mapped file, or a buffer a reader decoded
// into). AssembleCloud turns columns into a PointCloud: x/y/z in double with the origin shift,
// NaN/Inf points dropped, other columns mapped by name to channels (intensity, time, ring,
// label, rgb, source) or kept as float extras. Readers only describe layouts; the conversion
// loops live in one place and are typed once per column, not per point.

#include "landmarker/core/point_cloud.h"
#include "landmarker/io/cloud_io.h"

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace landmarker::io_detail {

enum class Scalar : std::uint8_t { kI8, kU8, kI16, kU16, kI32, kU32, kI64, kU64, kF32, kF64 };

/// PCD type letter ('F', 'U', 'I') and size in bytes -> scalar; nullopt if not a valid pair.
std::optional<Scalar> ScalarFromPcd(char type, int size);
int ScalarSize(Scalar s);
char ScalarTypeChar(Scalar s);  ///< 'F', 'U' or 'I'
bool IsFloat(Scalar s);

/// What a column becomes in the PointCloud.
enum class Role : std::uint8_t {
  kAuto,  ///< decide from the name (RoleFromName)
  kX,
  kY,
  kZ,
  kIntensity,  ///< intensity, reflectance
  kTime,       ///< time, timestamp, t, gps_time; integer types are nanoseconds
  kRing,       ///< ring, laser_number, laser_id
  kLabel,      ///< label, classification
  kRgb,        ///< rgb, rgba: packed 0x(AA)RRGGBB (float bits or integer); alpha dropped
  kRed,
  kGreen,
  kBlue,    ///< separate colour components (8 or 16 bit, or float 0..1)
  kSource,  ///< source (our own writer's scan index)
  kExtra,   ///< kept as a float channel under its name
  kSkip,    ///< padding ("_")
};

/// Role of a field called `name` (case-insensitive).
Role RoleFromName(std::string_view name);

struct Column {
  std::string name;
  Scalar type = Scalar::kF32;
  const std::uint8_t* base = nullptr;  ///< bytes of point 0
  std::size_t stride = 0;              ///< bytes from one point to the next
  bool big_endian = false;
  double scale = 1.0;  ///< value = raw * scale + offset (LAS coordinates)
  double offset = 0.0;
  std::uint64_t mask = ~std::uint64_t{0};  ///< applied to integer raw values (LAS class bits)
  Role role = Role::kAuto;
};

/// Appends the columns of one file field: a COUNT 1 field keeps its name and role kAuto; the
/// elements of a COUNT n field become extras "name_0" .. "name_{n-1}"; "_" is padding.
void AddFieldColumns(std::vector<Column>& columns, const std::string& name, Scalar type, int count,
                     const std::uint8_t* base, std::size_t stride, bool big_endian);

struct Records {
  std::size_t count = 0;
  std::vector<Column> columns;
  Eigen::Vector3d file_origin = Eigen::Vector3d::Zero();  ///< from our header comment
};

/// Decodes `records` into result.cloud and fills invalid_points, shifted and bounds. Throws
/// InputError(path, ...) when x, y or z is missing.
void AssembleCloud(const Records& records, const CloudReadOptions& options, std::string_view path,
                   CloudReadResult& result);

/// Parses "landmarker origin X Y Z" (the text after "#" or "comment"); nullopt if it is not
/// such a line, InputError if it is one but malformed.
std::optional<Eigen::Vector3d> ParseOriginComment(std::string_view text, std::string_view path);

}  // namespace landmarker::io_detail

// LAS 1.0-1.4, uncompressed (ASPRS specification R15 for 1.4). Point records are read in
// place: X Y Z are int32 with the header's scale and offset applied in double (so the origin
// shift sees exact world coordinates); intensity, classification (the label channel), GPS time
// and RGB map onto channels. Formats 0-10 share these offsets (4, 5, 9, 10 add waveform
// packets, ignored). A point format with bit 6 or 7 set is LASzip-compressed: refused.
#include "io/columns.h"
#include "io/readers.h"
#include "landmarker/core/error.h"

#include <fmt/format.h>

#include <cmath>
#include <cstring>

namespace landmarker::io_detail {
namespace {

template <class T>
T Load(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

struct LasLayout {
  std::size_t min_record;
  bool legacy;     ///< formats 0-5: 5-bit classification in byte 15
  int gps_offset;  ///< -1: none
  int rgb_offset;  ///< -1: none
  int nir_offset;  ///< -1: none
};

std::optional<LasLayout> LayoutOf(int format) {
  switch (format) {
    case 0:
      return LasLayout{20, true, -1, -1, -1};
    case 1:
      return LasLayout{28, true, 20, -1, -1};
    case 2:
      return LasLayout{26, true, -1, 20, -1};
    case 3:
      return LasLayout{34, true, 20, 28, -1};
    case 4:
      return LasLayout{57, true, 20, -1, -1};
    case 5:
      return LasLayout{63, true, 20, 28, -1};
    case 6:
      return LasLayout{30, false, 22, -1, -1};
    case 7:
      return LasLayout{36, false, 22, 30, -1};
    case 8:
      return LasLayout{38, false, 22, 30, 36};
    case 9:
      return LasLayout{59, false, 22, -1, -1};
    case 10:
      return LasLayout{67, false, 22, 30, 36};
    default:
      return std::nullopt;
  }
}

}  // namespace

std::string LazHint(const std::string& path) {
  return fmt::format(
      "LAZ (LASzip-compressed) is not supported: decompress it first, e.g. "
      "'laszip -i {0} -o out.las' or 'pdal translate {0} out.las'",
      path);
}

CloudReadResult ReadLas(const MappedFile& file, const std::string& path,
                        const CloudReadOptions& options) {
  const std::uint8_t* d = file.data();
  const std::size_t size = file.size();
  if (size < 227)
    throw InputError(path, fmt::format("truncated LAS header ({} bytes, need 227)", size));
  if (std::memcmp(d, "LASF", 4) != 0) throw InputError(path, "not a LAS file (no LASF signature)");
  const int major = d[24];
  const int minor = d[25];
  if (major != 1 || minor > 4) {
    throw InputError(path,
                     fmt::format("unsupported LAS version {}.{} (expected 1.0-1.4)", major, minor));
  }
  const std::size_t header_size = Load<std::uint16_t>(d + 94);
  const std::size_t point_offset = Load<std::uint32_t>(d + 96);
  const int format_byte = d[104];
  const std::size_t record_length = Load<std::uint16_t>(d + 105);
  const std::uint64_t legacy_count = Load<std::uint32_t>(d + 107);
  if (format_byte & 0xC0) throw InputError(path, LazHint(path));
  const int format = format_byte & 0x3F;
  const auto layout = LayoutOf(format);
  if (!layout)
    throw InputError(path, fmt::format("unsupported LAS point format {} (expected 0-10)", format));
  if (header_size < 227 || header_size > size) {
    throw InputError(path, fmt::format("bad LAS header size {}", header_size));
  }
  std::uint64_t count = legacy_count;
  if (minor >= 4) {
    if (header_size < 375 || size < 375) {
      throw InputError(path,
                       fmt::format("LAS 1.4 header size {} is smaller than 375", header_size));
    }
    const std::uint64_t count64 = Load<std::uint64_t>(d + 247);
    if (count64 != 0) {
      if (legacy_count != 0 && legacy_count != count64) {
        throw InputError(path, fmt::format("legacy point count {} contradicts the 1.4 count {}",
                                           legacy_count, count64));
      }
      count = count64;
    }
  }
  if (record_length < layout->min_record) {
    throw InputError(path, fmt::format("point record length {} is too short for point format {} "
                                       "(needs {})",
                                       record_length, format, layout->min_record));
  }
  if (point_offset < header_size || point_offset > size) {
    throw InputError(path, fmt::format("offset to point data {} is outside the file ({} bytes)",
                                       point_offset, size));
  }
  const std::size_t available = size - point_offset;
  if (count > available / record_length) {
    throw InputError(path, fmt::format("truncated: {} points of {} bytes need more than the {} "
                                       "bytes after the header",
                                       count, record_length, available));
  }
  double scale[3];
  double offset[3];
  for (int k = 0; k < 3; ++k) {
    scale[k] = Load<double>(d + 131 + 8 * k);
    offset[k] = Load<double>(d + 155 + 8 * k);
    if (!std::isfinite(scale[k]) || scale[k] == 0.0 || !std::isfinite(offset[k])) {
      throw InputError(
          path, fmt::format("bad LAS scale {} / offset {} for {}", scale[k], offset[k], "xyz"[k]));
    }
  }

  CloudReadResult result;
  result.format = CloudFormat::kLas;
  result.encoding = fmt::format("LAS {}.{} point format {}", major, minor, format);
  result.points_in_file = count;
  result.width = count;
  Records records;
  records.count = count;
  const std::uint8_t* base = d + point_offset;
  auto add = [&](const char* name, Scalar type, std::size_t at, Role role) {
    Column c;
    c.name = name;
    c.type = type;
    c.base = base + at;
    c.stride = record_length;
    c.role = role;
    records.columns.push_back(c);
    result.fields.push_back({name, ScalarTypeChar(type), ScalarSize(type), 1});
    return &records.columns.back();
  };
  const Role xyz_roles[3] = {Role::kX, Role::kY, Role::kZ};
  const char* xyz_names[3] = {"X", "Y", "Z"};
  records.columns.reserve(10);
  for (int k = 0; k < 3; ++k) {
    Column* c = add(xyz_names[k], Scalar::kI32, 4 * static_cast<std::size_t>(k), xyz_roles[k]);
    c->scale = scale[k];
    c->offset = offset[k];
  }
  add("intensity", Scalar::kU16, 12, Role::kIntensity);
  if (layout->legacy) {
    add("classification", Scalar::kU8, 15, Role::kLabel)->mask = 0x1F;
  } else {
    add("classification", Scalar::kU8, 16, Role::kLabel);
  }
  if (layout->gps_offset >= 0) {
    add("gps_time", Scalar::kF64, static_cast<std::size_t>(layout->gps_offset), Role::kTime);
  }
  if (layout->rgb_offset >= 0) {
    const auto at = static_cast<std::size_t>(layout->rgb_offset);
    add("red", Scalar::kU16, at, Role::kRed);
    add("green", Scalar::kU16, at + 2, Role::kGreen);
    add("blue", Scalar::kU16, at + 4, Role::kBlue);
  }
  if (layout->nir_offset >= 0) {
    add("nir", Scalar::kU16, static_cast<std::size_t>(layout->nir_offset), Role::kExtra);
  }
  AssembleCloud(records, options, path, result);
  return result;
}

}  // namespace landmarker::io_detail

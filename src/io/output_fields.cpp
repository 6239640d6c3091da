#include "io/output_fields.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <ostream>
#include <set>

namespace landmarker::io_detail {
namespace {

template <class T>
const std::uint8_t* Bytes(const std::vector<T>& v) {
  return reinterpret_cast<const std::uint8_t*>(v.data());
}

std::string SafeExtraName(const std::string& raw, std::set<std::string>& used) {
  std::string name;
  for (char c : raw) {
    const auto u = static_cast<unsigned char>(c);
    name += (std::isgraph(u) ? c : '_');
  }
  if (name.empty()) name = "extra";
  auto ok = [&](const std::string& n) { return !used.count(n) && RoleFromName(n) == Role::kExtra; };
  std::string candidate = name;
  for (int k = 2; !ok(candidate); ++k) candidate = fmt::format("{}_{}", name, k);
  used.insert(candidate);
  return candidate;
}

}  // namespace

OutputFields BuildOutputFields(const PointCloud& cloud, ColourStyle colour) {
  cloud.CheckConsistent();
  OutputFields out;
  auto add = [&](std::string name, Scalar type, const std::uint8_t* src, std::size_t stride) {
    out.fields.push_back({std::move(name), type, src, stride});
  };
  const auto* points = reinterpret_cast<const std::uint8_t*>(cloud.points.data());
  const std::size_t point_stride = sizeof(Eigen::Vector3f);
  add("x", Scalar::kF32, points, point_stride);
  add("y", Scalar::kF32, points ? points + 4 : nullptr, point_stride);
  add("z", Scalar::kF32, points ? points + 8 : nullptr, point_stride);
  if (cloud.has_intensity()) add("intensity", Scalar::kF32, Bytes(cloud.intensity), 4);
  if (cloud.has_time()) add("time", Scalar::kF64, Bytes(cloud.time), 8);
  if (cloud.has_ring()) add("ring", Scalar::kU16, Bytes(cloud.ring), 2);
  if (cloud.has_label()) add("label", Scalar::kU32, Bytes(cloud.label), 4);
  if (cloud.has_rgb()) {
    if (colour == ColourStyle::kPacked) {
      add("rgb", Scalar::kU32, Bytes(cloud.rgb), 4);
    } else {
      const char* names[3] = {"red", "green", "blue"};
      for (int k = 0; k < 3; ++k) {
        auto& c = out.components[k];
        c.resize(cloud.size());
        const int shift = 16 - 8 * k;
        for (std::size_t i = 0; i < cloud.size(); ++i) {
          c[i] = static_cast<std::uint8_t>((cloud.rgb[i] >> shift) & 0xFF);
        }
        add(names[k], Scalar::kU8, c.data(), 1);
      }
    }
  }
  if (cloud.has_source()) add("source", Scalar::kU32, Bytes(cloud.source), 4);
  std::set<std::string> used;
  for (const auto& f : out.fields) used.insert(f.name);
  for (const auto& e : cloud.extra) {
    add(SafeExtraName(e.name, used), Scalar::kF32, Bytes(e.values), 4);
  }
  for (const auto& f : out.fields) out.record_size += f.size();
  return out;
}

void WriteRecords(std::ostream& out, const OutputFields& f, std::size_t n) {
  constexpr std::size_t kChunk = 1 << 14;
  std::vector<std::uint8_t> buffer(std::min(n, kChunk) * f.record_size);
  for (std::size_t begin = 0; begin < n; begin += kChunk) {
    const std::size_t m = std::min(kChunk, n - begin);
    std::size_t offset = 0;
    for (const auto& field : f.fields) {
      const std::size_t size = field.size();
      const std::uint8_t* src = field.src + begin * field.stride;
      std::uint8_t* dst = buffer.data() + offset;
      for (std::size_t i = 0; i < m; ++i, src += field.stride, dst += f.record_size) {
        std::memcpy(dst, src, size);
      }
      offset += size;
    }
    out.write(reinterpret_cast<const char*>(buffer.data()),
              static_cast<std::streamsize>(m * f.record_size));
  }
}

std::string FormatOrigin(const Eigen::Vector3d& origin) {
  return fmt::format("{} {} {}", origin.x(), origin.y(), origin.z());
}

}  // namespace landmarker::io_detail

// Column decoding: each column is converted by a loop instantiated for its (source type,
// byte order, destination type), chosen once per column; the loops themselves do a memcpy and a
// cast per value. Coordinates go through double (scale/offset, origin shift) except for the
// common packed little-endian float32 x y z, which is copied straight into the points.
#include "io/columns.h"

#include "io/huge_pages.h"

#include "landmarker/core/error.h"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <set>
#include <type_traits>

namespace landmarker::io_detail {
namespace {

constexpr std::size_t kChunk = 4096;

template <class T>
T ByteSwapped(T v) {
  if constexpr (sizeof(T) == 1) {
    return v;
  } else {
    std::uint8_t bytes[sizeof(T)];
    std::memcpy(bytes, &v, sizeof(T));
    std::reverse(bytes, bytes + sizeof(T));
    std::memcpy(&v, bytes, sizeof(T));
    return v;
  }
}

/// Saturating conversion; NaN becomes 0 for integer destinations (no undefined behaviour).
template <class Dst, class Src>
Dst Convert(Src v) {
  if constexpr (std::is_floating_point_v<Dst>) {
    return static_cast<Dst>(v);
  } else if constexpr (std::is_floating_point_v<Src>) {
    if (!(v == v)) return Dst{0};
    if (v <= static_cast<Src>(std::numeric_limits<Dst>::lowest())) {
      return std::numeric_limits<Dst>::lowest();
    }
    if (v >= static_cast<Src>(std::numeric_limits<Dst>::max()))
      return std::numeric_limits<Dst>::max();
    return static_cast<Dst>(v);
  } else if constexpr (std::is_signed_v<Src>) {
    const std::int64_t w = v;
    if constexpr (std::is_signed_v<Dst>) {
      constexpr std::int64_t lo = std::numeric_limits<Dst>::lowest();
      constexpr std::int64_t hi = std::numeric_limits<Dst>::max();
      return static_cast<Dst>(std::clamp(w, lo, hi));
    } else {
      if (w < 0) return Dst{0};
      constexpr std::uint64_t hi = std::numeric_limits<Dst>::max();
      return static_cast<Dst>(std::min(static_cast<std::uint64_t>(w), hi));
    }
  } else {
    const std::uint64_t w = v;
    constexpr std::uint64_t hi = static_cast<std::uint64_t>(std::numeric_limits<Dst>::max());
    return static_cast<Dst>(std::min(w, hi));
  }
}

template <class Dst, class Src, bool kSwap>
void DecodeTyped(const Column& c, std::size_t begin, std::size_t n, Dst* out) {
  const std::uint8_t* p = c.base + begin * c.stride;
  const bool affine = c.scale != 1.0 || c.offset != 0.0;
  const bool masked = std::is_integral_v<Src> && c.mask != ~std::uint64_t{0};
  for (std::size_t i = 0; i < n; ++i, p += c.stride) {
    Src v;
    std::memcpy(&v, p, sizeof(Src));
    if constexpr (kSwap) v = ByteSwapped(v);
    if constexpr (std::is_integral_v<Src>) {
      if (masked) v = static_cast<Src>(static_cast<std::uint64_t>(v) & c.mask);
    }
    if (affine) {
      out[i] = Convert<Dst>(static_cast<double>(v) * c.scale + c.offset);
    } else {
      out[i] = Convert<Dst>(v);
    }
  }
}

template <class Dst, bool kSwap>
void DecodeSwap(const Column& c, std::size_t begin, std::size_t n, Dst* out) {
  switch (c.type) {
    case Scalar::kI8:
      return DecodeTyped<Dst, std::int8_t, kSwap>(c, begin, n, out);
    case Scalar::kU8:
      return DecodeTyped<Dst, std::uint8_t, kSwap>(c, begin, n, out);
    case Scalar::kI16:
      return DecodeTyped<Dst, std::int16_t, kSwap>(c, begin, n, out);
    case Scalar::kU16:
      return DecodeTyped<Dst, std::uint16_t, kSwap>(c, begin, n, out);
    case Scalar::kI32:
      return DecodeTyped<Dst, std::int32_t, kSwap>(c, begin, n, out);
    case Scalar::kU32:
      return DecodeTyped<Dst, std::uint32_t, kSwap>(c, begin, n, out);
    case Scalar::kI64:
      return DecodeTyped<Dst, std::int64_t, kSwap>(c, begin, n, out);
    case Scalar::kU64:
      return DecodeTyped<Dst, std::uint64_t, kSwap>(c, begin, n, out);
    case Scalar::kF32:
      return DecodeTyped<Dst, float, kSwap>(c, begin, n, out);
    case Scalar::kF64:
      return DecodeTyped<Dst, double, kSwap>(c, begin, n, out);
  }
}

/// Values begin..begin+n of column `c`, converted to Dst.
template <class Dst>
void Decode(const Column& c, std::size_t begin, std::size_t n, Dst* out) {
  constexpr bool kHostBig = std::endian::native == std::endian::big;
  if (c.big_endian != kHostBig) {
    DecodeSwap<Dst, true>(c, begin, n, out);
  } else {
    DecodeSwap<Dst, false>(c, begin, n, out);
  }
}

template <class Dst>
std::vector<Dst> DecodeAll(const Column& c, std::size_t n) {
  std::vector<Dst> out;
  ReserveHuge(out, n);
  out.resize(n);
  if (n > 0) Decode(c, 0, n, out.data());
  return out;
}

/// Packed colour: float fields hold the bits (PCL's convention), integers the value.
std::vector<std::uint32_t> DecodePackedRgb(const Column& c, std::size_t n) {
  std::vector<std::uint32_t> out;
  if (ScalarSize(c.type) == 4) {
    Column bits = c;
    bits.type = Scalar::kU32;
    out = DecodeAll<std::uint32_t>(bits, n);
  } else {
    out = DecodeAll<std::uint32_t>(c, n);
  }
  for (auto& v : out) v &= 0x00FFFFFFu;
  return out;
}

/// Combines separate components: 16-bit values (any above 255) are reduced to 8 bits, float
/// components in 0..1 scaled to 0..255.
std::vector<std::uint32_t> CombineRgb(const Column& r, const Column& g, const Column& b,
                                      std::size_t n) {
  const Column* cols[3] = {&r, &g, &b};
  std::vector<float> comp[3];
  float max_value = 0.0f;
  bool any_float = false;
  for (int k = 0; k < 3; ++k) {
    comp[k] = DecodeAll<float>(*cols[k], n);
    any_float = any_float || IsFloat(cols[k]->type);
    for (float v : comp[k]) max_value = std::max(max_value, v);
  }
  float factor = 1.0f;
  if (any_float && max_value <= 1.0f) {
    factor = 255.0f;
  } else if (max_value > 255.0f) {
    factor = 1.0f / 256.0f;
  }
  std::vector<std::uint32_t> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t packed = 0;
    for (int k = 0; k < 3; ++k) {
      const float v = factor == 255.0f ? std::round(comp[k][i] * factor) : comp[k][i] * factor;
      packed = (packed << 8) | Convert<std::uint8_t>(v);
    }
    out[i] = packed;
  }
  return out;
}

template <class T>
void Compact(std::vector<T>& v, const std::vector<std::uint8_t>& keep) {
  if (keep.empty() || v.empty()) return;
  std::size_t j = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (keep[i]) v[j++] = v[i];
  }
  v.resize(j);
}

bool IsPackedFloatXyz(const Column& x, const Column& y, const Column& z) {
  constexpr bool kHostBig = std::endian::native == std::endian::big;
  auto plain = [&](const Column& c) {
    return c.type == Scalar::kF32 && c.big_endian == kHostBig && c.scale == 1.0 && c.offset == 0.0;
  };
  return plain(x) && plain(y) && plain(z) && x.stride == y.stride && x.stride == z.stride &&
         y.base == x.base + 4 && z.base == x.base + 8;
}

struct XyzResult {
  std::uint64_t invalid = 0;
  Eigen::Vector3d min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d max = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
  std::vector<std::uint8_t> keep;  ///< empty when every point is valid
};

void MarkInvalid(XyzResult& r, std::size_t i, std::size_t n) {
  if (r.keep.empty()) r.keep.assign(n, 1);
  r.keep[i] = 0;
  ++r.invalid;
}

/// The common case: packed float32 x y z, copied as is. One tight loop (no calls, bounds in
/// registers, non-finite values only counted); a second pass runs only if the file has NaN/Inf.
void ReadPackedFloatXyz(const Column& x, std::size_t n, std::vector<Eigen::Vector3f>& points,
                        XyzResult& r) {
  static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float), "points must be packed floats");
  float* out = reinterpret_cast<float*>(points.data());
  const std::uint8_t* src = x.base;
  const std::size_t stride = x.stride;
  if (stride == 3 * sizeof(float)) {
    if (n > 0) std::memcpy(out, src, n * stride);
  } else {
    for (std::size_t i = 0; i < n; ++i)
      std::memcpy(out + 3 * i, src + i * stride, 3 * sizeof(float));
  }
  constexpr float kInf = std::numeric_limits<float>::infinity();
  float lo0 = kInf, lo1 = kInf, lo2 = kInf, hi0 = -kInf, hi1 = -kInf, hi2 = -kInf;
  std::size_t bad = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const float a = out[3 * i], b = out[3 * i + 1], c = out[3 * i + 2];
    // NaN never wins these comparisons; infinities are counted and handled below.
    lo0 = a < lo0 ? a : lo0;
    lo1 = b < lo1 ? b : lo1;
    lo2 = c < lo2 ? c : lo2;
    hi0 = a > hi0 ? a : hi0;
    hi1 = b > hi1 ? b : hi1;
    hi2 = c > hi2 ? c : hi2;
    bad += !(a - a == 0.0f) | !(b - b == 0.0f) | !(c - c == 0.0f);
  }
  if (bad > 0) {
    lo0 = lo1 = lo2 = kInf;
    hi0 = hi1 = hi2 = -kInf;
    for (std::size_t i = 0; i < n; ++i) {
      const float a = out[3 * i], b = out[3 * i + 1], c = out[3 * i + 2];
      if (std::isfinite(a) && std::isfinite(b) && std::isfinite(c)) {
        lo0 = std::min(lo0, a), lo1 = std::min(lo1, b), lo2 = std::min(lo2, c);
        hi0 = std::max(hi0, a), hi1 = std::max(hi1, b), hi2 = std::max(hi2, c);
      } else {
        MarkInvalid(r, i, n);
      }
    }
  }
  r.min = Eigen::Vector3d(lo0, lo1, lo2);
  r.max = Eigen::Vector3d(hi0, hi1, hi2);
}

/// Any coordinate types: decoded to double in chunks; stored as float relative to `shift`.
void ReadGenericXyz(const Column* xyz[3], std::size_t n, const Eigen::Vector3d& shift,
                    bool first_pass, std::vector<Eigen::Vector3f>& points, XyzResult& r) {
  double buf[3][kChunk];
  for (std::size_t begin = 0; begin < n; begin += kChunk) {
    const std::size_t m = std::min(kChunk, n - begin);
    for (int k = 0; k < 3; ++k) Decode(*xyz[k], begin, m, buf[k]);
    for (std::size_t i = 0; i < m; ++i) {
      const Eigen::Vector3d v(buf[0][i], buf[1][i], buf[2][i]);
      points[begin + i] = (v - shift).cast<float>();
      if (!first_pass) continue;
      if (v.allFinite()) {
        r.min = r.min.cwiseMin(v);
        r.max = r.max.cwiseMax(v);
      } else {
        MarkInvalid(r, begin + i, n);
      }
    }
  }
}

/// Packed float coordinates shifted: re-read in double so the subtraction does not round twice.
void ShiftPackedFloatXyz(const Column& x, std::size_t n, const Eigen::Vector3d& shift,
                         std::vector<Eigen::Vector3f>& points) {
  const std::uint8_t* p = x.base;
  for (std::size_t i = 0; i < n; ++i, p += x.stride) {
    float v[3];
    std::memcpy(v, p, sizeof(v));
    points[i] = (Eigen::Vector3d(v[0], v[1], v[2]) - shift).cast<float>();
  }
}

std::string UniqueName(std::string name, std::set<std::string>& used) {
  if (name.empty()) name = "field";
  if (used.insert(name).second) return name;
  for (int k = 2;; ++k) {
    std::string candidate = fmt::format("{}_{}", name, k);
    if (used.insert(candidate).second) return candidate;
  }
}

}  // namespace

void AssembleCloud(const Records& records, const CloudReadOptions& options, std::string_view path,
                   CloudReadResult& result) {
  const std::size_t n = records.count;
  std::vector<Column> columns = records.columns;
  for (Column& c : columns) {
    if (c.role == Role::kAuto) c.role = RoleFromName(c.name);
  }
  const Column* xyz[3] = {nullptr, nullptr, nullptr};
  for (const Column& c : columns) {
    const int k = c.role == Role::kX ? 0 : c.role == Role::kY ? 1 : c.role == Role::kZ ? 2 : -1;
    if (k >= 0 && !xyz[k]) xyz[k] = &c;
  }
  if (!xyz[0] || !xyz[1] || !xyz[2]) {
    std::string names;
    for (const Column& c : columns) names += (names.empty() ? "" : " ") + c.name;
    throw InputError(
        path, fmt::format("no x, y and z fields (fields: {})", names.empty() ? "none" : names));
  }

  PointCloud& cloud = result.cloud;
  cloud = PointCloud();
  ReserveHuge(cloud.points, n);
  cloud.points.resize(n);  // Eigen's default constructor leaves the memory untouched
  XyzResult xr;
  const bool packed = IsPackedFloatXyz(*xyz[0], *xyz[1], *xyz[2]);
  if (packed) {
    ReadPackedFloatXyz(*xyz[0], n, cloud.points, xr);
  } else {
    ReadGenericXyz(xyz, n, Eigen::Vector3d::Zero(), /*first_pass=*/true, cloud.points, xr);
  }
  const bool any_valid = xr.invalid < n;
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();
  if (any_valid && std::max(xr.min.cwiseAbs().maxCoeff(), xr.max.cwiseAbs().maxCoeff()) >
                       options.shift_threshold) {
    shift = ((xr.min + xr.max) * 0.5).array().round().matrix();
    if (packed) {
      ShiftPackedFloatXyz(*xyz[0], n, shift, cloud.points);
    } else {
      ReadGenericXyz(xyz, n, shift, /*first_pass=*/false, cloud.points, xr);
    }
  }
  cloud.origin = records.file_origin + shift;
  result.shifted = shift != Eigen::Vector3d::Zero();
  result.invalid_points = xr.invalid;
  result.bounds_min =
      any_valid ? Eigen::Vector3d(records.file_origin + xr.min) : Eigen::Vector3d::Zero();
  result.bounds_max =
      any_valid ? Eigen::Vector3d(records.file_origin + xr.max) : Eigen::Vector3d::Zero();

  // Channels: the first column of each role fills the channel; later ones become extras.
  std::set<std::string> used = {"x",    "y",     "z",   "intensity", "time",
                                "ring", "label", "rgb", "source"};
  const Column* rgb_parts[3] = {nullptr, nullptr, nullptr};
  std::vector<const Column*> extras;
  for (const Column& c : columns) {
    if (&c == xyz[0] || &c == xyz[1] || &c == xyz[2]) continue;
    switch (c.role) {
      case Role::kIntensity:
        if (cloud.intensity.empty() && n > 0) {
          cloud.intensity = DecodeAll<float>(c, n);
          continue;
        }
        break;
      case Role::kTime:
        if (cloud.time.empty() && n > 0) {
          Column t = c;
          if (!IsFloat(t.type) && t.scale == 1.0) t.scale = 1e-9;  // integer times are ns
          cloud.time = DecodeAll<double>(t, n);
          continue;
        }
        break;
      case Role::kRing:
        if (cloud.ring.empty() && n > 0) {
          cloud.ring = DecodeAll<std::uint16_t>(c, n);
          continue;
        }
        break;
      case Role::kLabel:
        if (cloud.label.empty() && n > 0) {
          cloud.label = DecodeAll<std::uint32_t>(c, n);
          continue;
        }
        break;
      case Role::kRgb:
        if (cloud.rgb.empty() && n > 0) {
          cloud.rgb = DecodePackedRgb(c, n);
          continue;
        }
        break;
      case Role::kSource:
        if (cloud.source.empty() && n > 0) {
          cloud.source = DecodeAll<std::uint32_t>(c, n);
          continue;
        }
        break;
      case Role::kRed:
      case Role::kGreen:
      case Role::kBlue: {
        const int k = static_cast<int>(c.role) - static_cast<int>(Role::kRed);
        if (!rgb_parts[k]) {
          rgb_parts[k] = &c;
          continue;
        }
        break;
      }
      case Role::kSkip:
        continue;
      default:
        break;
    }
    extras.push_back(&c);
  }
  const bool have_components = rgb_parts[0] && rgb_parts[1] && rgb_parts[2];
  if (have_components && cloud.rgb.empty() && n > 0) {
    cloud.rgb = CombineRgb(*rgb_parts[0], *rgb_parts[1], *rgb_parts[2], n);
  } else {
    // Incomplete colour (or a packed rgb field as well): keep the components as extras.
    for (const Column* part : rgb_parts) {
      if (part) extras.push_back(part);
    }
  }
  for (const Column* c : extras) {
    ExtraChannel channel;
    channel.name = UniqueName(c->name, used);
    if (n > 0) channel.values = DecodeAll<float>(*c, n);
    cloud.extra.push_back(std::move(channel));
  }

  if (!xr.keep.empty()) {
    Compact(cloud.points, xr.keep);
    Compact(cloud.intensity, xr.keep);
    Compact(cloud.time, xr.keep);
    Compact(cloud.ring, xr.keep);
    Compact(cloud.label, xr.keep);
    Compact(cloud.rgb, xr.keep);
    Compact(cloud.source, xr.keep);
    for (auto& e : cloud.extra) Compact(e.values, xr.keep);
  }
}

}  // namespace landmarker::io_detail

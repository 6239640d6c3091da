#include "io/columns.h"

#include "io/text_scan.h"
#include "landmarker/core/error.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>

namespace landmarker::io_detail {

std::optional<Scalar> ScalarFromPcd(char type, int size) {
  switch (std::toupper(static_cast<unsigned char>(type))) {
    case 'F':
      if (size == 4) return Scalar::kF32;
      if (size == 8) return Scalar::kF64;
      return std::nullopt;
    case 'U':
      if (size == 1) return Scalar::kU8;
      if (size == 2) return Scalar::kU16;
      if (size == 4) return Scalar::kU32;
      if (size == 8) return Scalar::kU64;
      return std::nullopt;
    case 'I':
      if (size == 1) return Scalar::kI8;
      if (size == 2) return Scalar::kI16;
      if (size == 4) return Scalar::kI32;
      if (size == 8) return Scalar::kI64;
      return std::nullopt;
    default:
      return std::nullopt;
  }
}

int ScalarSize(Scalar s) {
  switch (s) {
    case Scalar::kI8:
    case Scalar::kU8:
      return 1;
    case Scalar::kI16:
    case Scalar::kU16:
      return 2;
    case Scalar::kI32:
    case Scalar::kU32:
    case Scalar::kF32:
      return 4;
    case Scalar::kI64:
    case Scalar::kU64:
    case Scalar::kF64:
      return 8;
  }
  return 0;
}

char ScalarTypeChar(Scalar s) {
  switch (s) {
    case Scalar::kF32:
    case Scalar::kF64:
      return 'F';
    case Scalar::kU8:
    case Scalar::kU16:
    case Scalar::kU32:
    case Scalar::kU64:
      return 'U';
    default:
      return 'I';
  }
}

bool IsFloat(Scalar s) {
  return s == Scalar::kF32 || s == Scalar::kF64;
}

Role RoleFromName(std::string_view name) {
  std::string lower(name);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower == "x") return Role::kX;
  if (lower == "y") return Role::kY;
  if (lower == "z") return Role::kZ;
  if (lower == "intensity" || lower == "reflectance") return Role::kIntensity;
  if (lower == "time" || lower == "timestamp" || lower == "t" || lower == "gps_time") {
    return Role::kTime;
  }
  if (lower == "ring" || lower == "laser_number" || lower == "laser_id") return Role::kRing;
  if (lower == "label" || lower == "classification") return Role::kLabel;
  if (lower == "rgb" || lower == "rgba") return Role::kRgb;
  if (lower == "red") return Role::kRed;
  if (lower == "green") return Role::kGreen;
  if (lower == "blue") return Role::kBlue;
  if (lower == "source") return Role::kSource;
  if (lower == "_") return Role::kSkip;
  return Role::kExtra;
}

void AddFieldColumns(std::vector<Column>& columns, const std::string& name, Scalar type, int count,
                     const std::uint8_t* base, std::size_t stride, bool big_endian) {
  const std::size_t element = static_cast<std::size_t>(ScalarSize(type));
  for (int k = 0; k < count; ++k) {
    Column c;
    c.name = count == 1 ? name : fmt::format("{}_{}", name, k);
    c.type = type;
    c.base = base ? base + static_cast<std::size_t>(k) * element : nullptr;
    c.stride = stride;
    c.big_endian = big_endian;
    c.role = name == "_" ? Role::kSkip : (count == 1 ? Role::kAuto : Role::kExtra);
    columns.push_back(std::move(c));
  }
}

std::optional<Eigen::Vector3d> ParseOriginComment(std::string_view text, std::string_view path) {
  std::vector<std::string_view> tokens = SplitWhitespace(text);
  if (tokens.size() < 2 || tokens[0] != "landmarker" || tokens[1] != "origin") return std::nullopt;
  Eigen::Vector3d origin;
  bool ok = tokens.size() == 5;
  for (int i = 0; ok && i < 3; ++i) {
    const auto v = ParseDouble(tokens[static_cast<std::size_t>(i) + 2]);
    ok = v && std::isfinite(*v);
    if (ok) origin[i] = *v;
  }
  if (!ok) {
    throw InputError(
        path,
        fmt::format("bad origin comment '{}' (expected: landmarker origin X Y Z)", Trim(text)));
  }
  return origin;
}

}  // namespace landmarker::io_detail

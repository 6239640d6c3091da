#include "landmarker/dataset/calib_file.h"

#include "landmarker/core/atomic_file.h"
#include "landmarker/core/error.h"
#include "landmarker/geo/pose.h"

#include <fmt/format.h>

#include <cstdlib>
#include <sstream>

namespace landmarker {
namespace {

bool ParseNumbers(const std::string& text, std::vector<double>& out) {
  std::istringstream in(text);
  for (std::string token; in >> token;) {
    char* end = nullptr;
    const double x = std::strtod(token.c_str(), &end);
    if (end != token.c_str() + token.size()) return false;
    out.push_back(x);
  }
  return !out.empty();
}

}  // namespace

Eigen::Matrix3d CheckedRotation(const Eigen::Matrix3d& R, const std::string& file,
                                const std::string& key) {
  if (!R.allFinite())
    throw InputError(file, fmt::format("{}: rotation has non-finite values", key));
  const double error = OrthonormalityError(R);
  if (error > 1e-3) {
    throw InputError(file, fmt::format("{}: rotation is not orthonormal (max |R^T R - I| = {:.3g}, "
                                       "tolerance 1e-3)",
                                       key, error));
  }
  if (R.determinant() < 0.0) {
    throw InputError(file, fmt::format("{}: rotation has determinant {:.3f} (a reflection)", key,
                                       R.determinant()));
  }
  return NearestRotation(R);
}

CalibFile CalibFile::Read(const std::filesystem::path& path) {
  return Parse(ReadFileToString(path), path);
}

CalibFile CalibFile::Parse(const std::string& text, const std::filesystem::path& name) {
  CalibFile file;
  file.path_ = name;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string key = line.substr(0, colon);
    while (!key.empty() && std::isspace(static_cast<unsigned char>(key.back()))) key.pop_back();
    while (!key.empty() && std::isspace(static_cast<unsigned char>(key.front()))) key.erase(0, 1);
    std::vector<double> values;
    if (key.empty() || !ParseNumbers(line.substr(colon + 1), values)) continue;
    file.numbers_[key] = std::move(values);
  }
  return file;
}

std::vector<double> CalibFile::Numbers(const std::string& key, std::size_t expected) const {
  const auto it = numbers_.find(key);
  if (it == numbers_.end()) throw InputError(path_.string(), fmt::format("missing key '{}'", key));
  if (it->second.size() != expected) {
    throw InputError(path_.string(), fmt::format("key '{}': expected {} numbers, got {}", key,
                                                 expected, it->second.size()));
  }
  for (double x : it->second) {
    if (!std::isfinite(x))
      throw InputError(path_.string(), fmt::format("key '{}': non-finite value", key));
  }
  return it->second;
}

Eigen::Matrix<double, 3, 4> CalibFile::Matrix3x4(const std::string& key) const {
  const auto v = Numbers(key, 12);
  return Eigen::Map<const Eigen::Matrix<double, 3, 4, Eigen::RowMajor>>(v.data());
}

Eigen::Matrix3d CalibFile::Matrix3x3(const std::string& key) const {
  const auto v = Numbers(key, 9);
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(v.data());
}

Eigen::Vector3d CalibFile::Vector3(const std::string& key) const {
  const auto v = Numbers(key, 3);
  return {v[0], v[1], v[2]};
}

Eigen::Matrix3d CalibFile::Rotation(const std::string& key) const {
  return CheckedRotation(Matrix3x3(key), path_.string(), key);
}

Eigen::Isometry3d CalibFile::Transform3x4(const std::string& key) const {
  const Eigen::Matrix<double, 3, 4> M = Matrix3x4(key);
  return MakeIsometry(CheckedRotation(M.leftCols<3>(), path_.string(), key), M.col(3));
}

Eigen::Isometry3d CalibFile::Transform(const std::string& rotation_key,
                                       const std::string& translation_key) const {
  return MakeIsometry(Rotation(rotation_key), Vector3(translation_key));
}

}  // namespace landmarker

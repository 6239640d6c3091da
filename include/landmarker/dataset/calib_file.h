#pragma once
// KITTI-style calibration text files ("key: v v v" per line: calib_cam_to_cam.txt,
// calib_velo_to_cam.txt, calib_imu_to_velo.txt, odometry calib.txt, object calib/*.txt). Typed
// getters validate sizes and rotations and throw InputError naming the file and the key.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace landmarker {

class CalibFile {
 public:
  /// Reads `path`; lines without ':' are ignored, values that are not all numbers are kept as
  /// text only (e.g. calib_time). Throws InputError when the file cannot be read.
  static CalibFile Read(const std::filesystem::path& path);
  /// Parses `text` as if it were the file `name` (for tests).
  static CalibFile Parse(const std::string& text, const std::filesystem::path& name);

  bool Has(const std::string& key) const { return numbers_.count(key) > 0; }
  /// The numbers of `key`; throws when the key is missing or has not `expected` values.
  std::vector<double> Numbers(const std::string& key, std::size_t expected) const;
  Eigen::Matrix<double, 3, 4> Matrix3x4(const std::string& key) const;
  Eigen::Matrix3d Matrix3x3(const std::string& key) const;
  Eigen::Vector3d Vector3(const std::string& key) const;
  /// A 3x3 rotation: checked orthonormal (tolerance 1e-3, det +1) then snapped to the nearest
  /// exact rotation.
  Eigen::Matrix3d Rotation(const std::string& key) const;
  /// [R | T] from a 3x4 key (odometry "Tr") or from a rotation and a translation key.
  Eigen::Isometry3d Transform3x4(const std::string& key) const;
  Eigen::Isometry3d Transform(const std::string& rotation_key,
                              const std::string& translation_key) const;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::map<std::string, std::vector<double>> numbers_;
};

/// Validates that `R` is a rotation (tolerance 1e-3) and returns the nearest exact one; throws
/// InputError("FILE: KEY: ...") otherwise. Shared by every calibration reader.
Eigen::Matrix3d CheckedRotation(const Eigen::Matrix3d& R, const std::string& file,
                                const std::string& key);

}  // namespace landmarker

#pragma once
// The point cloud every module passes around: float32 local coordinates plus a double-precision
// origin (world = origin + point), and optional per-point channels that are either empty or have
// one value per point. Plain data on purpose: algorithms are free functions elsewhere.

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace landmarker {

/// A per-point field the reader found but that has no dedicated channel (kept as float32).
struct ExtraChannel {
  std::string name;
  std::vector<float> values;
};

struct PointCloud {
  std::vector<Eigen::Vector3f> points;  ///< local coordinates [m]
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< world = origin + point [m]

  std::vector<float> intensity;        ///< reflectance/intensity as stored by the sensor
  std::vector<double> time;            ///< per-point time [s] (absolute or sweep-relative)
  std::vector<std::uint16_t> ring;     ///< laser/ring index
  std::vector<std::uint32_t> label;    ///< semantic/instance label (SemanticKITTI encoding)
  std::vector<std::uint32_t> rgb;      ///< packed 0x00RRGGBB
  std::vector<std::uint32_t> source;   ///< index of the scan a map point came from
  std::vector<ExtraChannel> extra;     ///< other fields of the source file

  std::size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }
  bool has_intensity() const { return !intensity.empty(); }
  bool has_time() const { return !time.empty(); }
  bool has_ring() const { return !ring.empty(); }
  bool has_label() const { return !label.empty(); }
  bool has_rgb() const { return !rgb.empty(); }
  bool has_source() const { return !source.empty(); }

  /// Reserves room in points and in every channel that is in use.
  void Reserve(std::size_t n);
  /// Copies point i (with all its channels) of `other` to the end of this cloud; channels must
  /// be in use in both or in neither.
  void PushFrom(const PointCloud& other, std::size_t i);
  /// Keeps the points whose indices are given (in that order), with their channels.
  PointCloud Select(const std::vector<std::size_t>& indices) const;
  /// Throws std::logic_error if a channel is neither empty nor of size() length.
  void CheckConsistent() const;
};

}  // namespace landmarker

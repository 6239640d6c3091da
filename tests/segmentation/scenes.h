#pragma once
// Synthetic scenes and real-scan loading shared by the segmentation and pipeline tests:
// analytic shapes sampled with seeded noise (a ground plane, a vertical cylinder pole, a wall)
// and SemanticKITTI scans read straight from their files.

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace landmarker::test {

/// Points on z = z0 over [x0, x1] x [y0, y1] on a grid of `step` with +-noise in z.
inline void AddPlane(std::vector<Eigen::Vector3f>& out, double x0, double x1, double y0, double y1,
                     double z0, double step, double noise, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-noise, noise);
  for (double x = x0; x <= x1; x += step) {
    for (double y = y0; y <= y1; y += step) out.emplace_back(x, y, z0 + u(rng));
  }
}

/// A vertical wall x = x0 over [y0, y1] x [z0, z1].
inline void AddWall(std::vector<Eigen::Vector3f>& out, double x0, double y0, double y1, double z0,
                    double z1, double step, double noise, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-noise, noise);
  for (double y = y0; y <= y1; y += step) {
    for (double z = z0; z <= z1; z += step) out.emplace_back(x0 + u(rng), y, z);
  }
}

/// The surface of a vertical cylinder around (cx, cy) of `radius` from z0 to z1, sampled all
/// around (a map seen from many sides); rings every `dz`, `per_ring` points per ring.
inline void AddCylinder(std::vector<Eigen::Vector3f>& out, double cx, double cy, double radius,
                        double z0, double z1, double dz, int per_ring, double noise,
                        std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-noise, noise);
  for (double z = z0; z <= z1 + 1e-9; z += dz) {
    for (int k = 0; k < per_ring; ++k) {
      const double a = 2.0 * M_PI * k / per_ring;
      out.emplace_back(cx + (radius + u(rng)) * std::cos(a), cy + (radius + u(rng)) * std::sin(a), z);
    }
  }
}

/// x y z of a KITTI / SemanticKITTI .bin (float32 x y z reflectance).
inline std::vector<Eigen::Vector3f> ReadBinPoints(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<float> raw(std::filesystem::file_size(path) / sizeof(float));
  in.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(raw.size() * sizeof(float)));
  std::vector<Eigen::Vector3f> points(raw.size() / 4);
  for (std::size_t i = 0; i < points.size(); ++i) points[i] = {raw[4 * i], raw[4 * i + 1], raw[4 * i + 2]};
  return points;
}

/// uint32 per point of a SemanticKITTI .label file.
inline std::vector<std::uint32_t> ReadLabelWords(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<std::uint32_t> words(std::filesystem::file_size(path) / 4);
  in.read(reinterpret_cast<char*>(words.data()), static_cast<std::streamsize>(words.size() * 4));
  return words;
}

/// SemanticKITTI seq 07 scan `scan` of the real-data folder `data` with its label words; no
/// points when its files are absent (`name` says which).
struct LabelledScan {
  std::string name;
  std::vector<Eigen::Vector3f> points;
  std::vector<std::uint32_t> labels;
};
inline LabelledScan ReadSeq07Scan(const std::filesystem::path& data, int scan) {
  const std::string stem = "00000" + std::to_string(scan);
  LabelledScan s;
  s.name = "semantickitti_seq07/velodyne/" + stem + ".bin";
  const auto bin = data / s.name;
  const auto label = data / ("semantickitti_seq07/labels/" + stem + ".label");
  if (!std::filesystem::exists(bin) || !std::filesystem::exists(label)) return s;
  s.points = ReadBinPoints(bin);
  s.labels = ReadLabelWords(label);
  return s;
}

/// The points within a horizontal box.
inline std::vector<Eigen::Vector3f> Crop(const std::vector<Eigen::Vector3f>& points, float x0,
                                         float x1, float y0, float y1) {
  std::vector<Eigen::Vector3f> out;
  for (const auto& p : points) {
    if (p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1) out.push_back(p);
  }
  return out;
}

}  // namespace landmarker::test

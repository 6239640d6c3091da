#pragma once
// Internal: what a surface point looks like to the camera (albedo after procedural patterns,
// Lambert shading, sky) and to the LiDAR (reflectance after patterns: lane markings bright,
// windows dark).

#include "landmarker/sim/scene.h"

#include <Eigen/Core>

namespace landmarker::sim {

struct SurfaceLook {
  Eigen::Vector3f albedo;   ///< linear RGB
  float reflectance;        ///< LiDAR, at normal incidence
  Eigen::Vector3d normal;   ///< outward unit normal
  bool emissive = false;    ///< lamps and signal lights ignore shading
};

SurfaceLook LookAt(const SimScene& scene, int shape, const Eigen::Vector3d& point);
/// Linear RGB of the sky in direction `dir` (unit).
Eigen::Vector3f SkyColour(const Eigen::Vector3d& dir);
/// Linear RGB seen along `dir` at a hit at distance t.
Eigen::Vector3f ShadeHit(const SimScene& scene, const SurfaceLook& look, const Eigen::Vector3d& dir,
                         double t);
/// Linear [0, 1] -> 8-bit sRGB.
std::uint8_t ToSrgb8(float linear);

}  // namespace landmarker::sim

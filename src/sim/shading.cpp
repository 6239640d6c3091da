#include "shading.h"

#include "scene_builder.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace landmarker::sim {
namespace {

// Blocky value noise in [0, 1) on an integer lattice.
float Noise(double x, double y, double z = 0.0) {
  const auto ix = static_cast<std::int64_t>(std::floor(x));
  const auto iy = static_cast<std::int64_t>(std::floor(y));
  const auto iz = static_cast<std::int64_t>(std::floor(z));
  const std::uint64_t h = Mix64(static_cast<std::uint64_t>(ix) * 0x9E3779B1ULL ^
                                Mix64(static_cast<std::uint64_t>(iy) * 0x85EBCA77ULL ^
                                      static_cast<std::uint64_t>(iz) * 0xC2B2AE3DULL));
  return static_cast<float>(h >> 40) * (1.0f / 16777216.0f);
}

double Fract(double x) { return x - std::floor(x); }

void Asphalt(const SimScene& scene, const Eigen::Vector3d& uv, SurfaceLook& look) {
  const double s = uv.x(), d = uv.y(), a = std::abs(d);
  const double lane = scene.street.options().lane_width;
  const bool centre_dash = a < 0.07 && Fract(s / 9.0) < 0.35;
  const bool lane_edge = scene.street.options().parking_width > 0 && std::abs(a - lane) < 0.06;
  if (centre_dash || lane_edge) {
    look.albedo = Eigen::Vector3f(0.72f, 0.72f, 0.70f);
    look.reflectance = 0.62f;
    return;
  }
  look.albedo *= 0.85f + 0.3f * Noise(s * 5.0, d * 5.0);
}

void Paving(const Eigen::Vector3d& uv, SurfaceLook& look) {
  const double u = uv.x() / 0.4, v = uv.y() / 0.4;
  if (Fract(u) < 0.05 || Fract(v) < 0.05) {
    look.albedo *= 0.65f;
  } else {
    look.albedo *= 0.9f + 0.2f * Noise(u, v, 7.0);
  }
}

void Facade(const Shape& box, const SurfacePoint& sp, SurfaceLook& look) {
  const Eigen::Vector3d q = sp.local, e = box.extent;
  const Eigen::Vector3d n_local = box.rotation.transpose() * sp.normal;
  if (std::abs(n_local.z()) > 0.5) {  // roof
    look.albedo *= 0.6f;
    return;
  }
  const double u = std::abs(n_local.y()) > 0.5 ? q.x() + e.x() : q.y() + e.y();
  const double height = q.z() + e.z() - 1.0;  // boxes reach 1 m below the ground
  const double floor_height = 3.2;
  const double in_floor = Fract(height / floor_height) * floor_height;
  const double in_bay = Fract(u / 2.8) * 2.8;
  bool window = false;
  if (height < floor_height) {
    window = height > 0.4 && height < 2.6 && in_bay > 0.4 && in_bay < 2.4;  // shop fronts
  } else {
    window = in_floor > 1.0 && in_floor < 2.5 && in_bay > 0.8 && in_bay < 2.0 &&
             height < 2.0 * e.z() - 1.6;
  }
  if (window) {
    look.albedo = Eigen::Vector3f(0.05f, 0.07f, 0.09f);
    look.reflectance = 0.05f;
  } else if (in_floor < 0.18) {
    look.albedo *= 0.8f;  // floor ledges
  }
}

}  // namespace

SurfaceLook LookAt(const SimScene& scene, int shape_index, const Eigen::Vector3d& point) {
  const Shape& shape = scene.shapes[static_cast<std::size_t>(shape_index)];
  const Surface& surface = scene.surfaces[static_cast<std::size_t>(shape.surface)];
  const SurfacePoint sp = SurfaceAt(shape, point);
  SurfaceLook look{surface.albedo, surface.reflectance, sp.normal};
  switch (surface.pattern) {
    case Pattern::kPlain: break;
    case Pattern::kAsphalt: Asphalt(scene, sp.local, look); break;
    case Pattern::kPaving: Paving(sp.local, look); break;
    case Pattern::kGrass:
      look.albedo *= 0.7f + 0.6f * Noise(point.x() * 2.0, point.y() * 2.0, 3.0);
      break;
    case Pattern::kFacade: Facade(shape, sp, look); break;
    case Pattern::kLeaves:
      look.albedo *= 0.6f + 0.8f * Noise(point.x() * 5.0, point.y() * 5.0, point.z() * 5.0);
      break;
    case Pattern::kBark:
      look.albedo *= 0.7f + 0.6f * Noise(sp.local.x() * 4.0, sp.local.y() * 10.0, 11.0);
      break;
    case Pattern::kLamp: look.emissive = true; break;
  }
  return look;
}

Eigen::Vector3f SkyColour(const Eigen::Vector3d& dir) {
  const float up = static_cast<float>(std::clamp(dir.z(), 0.0, 1.0));
  const float k = std::sqrt(up);
  const Eigen::Vector3f horizon(0.70f, 0.78f, 0.88f), zenith(0.22f, 0.40f, 0.75f);
  return horizon + k * (zenith - horizon);
}

Eigen::Vector3f ShadeHit(const SimScene& scene, const SurfaceLook& look, const Eigen::Vector3d& dir,
                         double t) {
  Eigen::Vector3f colour;
  if (look.emissive) {
    colour = (look.albedo * 1.3f).cwiseMin(1.0f);
  } else {
    Eigen::Vector3d n = look.normal;
    if (n.dot(dir) > 0) n = -n;  // light the side the camera sees
    const float sun = static_cast<float>(std::max(0.0, n.dot(scene.sun)));
    const float sky = static_cast<float>(0.6 + 0.4 * n.z());
    const float a = static_cast<float>(scene.ambient);
    colour = look.albedo * (a * sky + (1.0f - a) * 1.25f * sun);
  }
  // A little aerial haze so that depth reads in the picture.
  const float haze = static_cast<float>(1.0 - std::exp(-t / 900.0));
  return colour + haze * (SkyColour(Eigen::Vector3d(dir.x(), dir.y(), 0.05)) - colour);
}

std::uint8_t ToSrgb8(float linear) {
  static const std::array<std::uint8_t, 4097> table = [] {
    std::array<std::uint8_t, 4097> t{};
    for (int i = 0; i <= 4096; ++i) {
      const double x = i / 4096.0;
      const double v = x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
      t[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
    }
    return t;
  }();
  const float c = std::clamp(linear, 0.0f, 1.0f);
  return table[static_cast<std::size_t>(std::lround(c * 4096.0f))];
}

}  // namespace landmarker::sim

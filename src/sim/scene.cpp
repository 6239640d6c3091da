// GenerateScene: runs the generation steps, orders the landmarks along the street and builds
// the ray-casting index. Also the SceneBuilder helpers shared by the steps.
#include "landmarker/sim/scene.h"

#include "scene_builder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace landmarker::sim {

std::uint64_t Mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

SceneBuilder::SceneBuilder(SimScene& scene_ref, std::uint64_t seed)
    : scene(scene_ref), seed_(Mix64(seed ^ 0x5ce9e5ce9e5ULL)) {}

int SceneBuilder::AddSurface(const Surface& surface) {
  scene.surfaces.push_back(surface);
  return static_cast<int>(scene.surfaces.size()) - 1;
}

int SceneBuilder::AddShape(const Shape& shape) {
  scene.shapes.push_back(shape);
  if (!ground_bvh_) ground_shapes_.push_back(shape);
  return static_cast<int>(scene.shapes.size()) - 1;
}

int SceneBuilder::NewSurface(const Eigen::Vector3f& albedo, float reflectance,
                             std::uint16_t semantic_class, Pattern pattern, int landmark) {
  Surface s;
  s.albedo = albedo;
  s.reflectance = reflectance;
  s.semantic = semantic_class;
  s.pattern = pattern;
  s.landmark = landmark;
  return AddSurface(s);
}

void SceneBuilder::FinishGround() { ground_bvh_ = std::make_unique<Bvh>(ground_shapes_); }

double SceneBuilder::GroundZ(const Eigen::Vector2d& xy) const {
  constexpr double kTop = 20000.0;
  Ray ray;
  ray.origin = Eigen::Vector3d(xy.x(), xy.y(), kTop);
  ray.direction = -Eigen::Vector3d::UnitZ();
  const RayHit hit = ground_bvh_->Cast(ray, 0.0, 2 * kTop);
  if (!hit.hit()) throw std::logic_error("simulator: no ground under a placed object");
  return kTop - hit.t;
}

Eigen::Matrix3d SceneBuilder::StreetFrame(double s) const {
  const Eigen::Vector2d t = street().Tangent(s), n = street().Left(s);
  Eigen::Matrix3d r;
  r << t.x(), n.x(), 0, t.y(), n.y(), 0, 0, 0, 1;
  return r;
}

bool SceneBuilder::Free(const Eigen::Vector2d& xy, double radius, double margin) const {
  for (const auto& f : footprints_) {
    if ((f.xy - xy).norm() < f.radius + radius + margin) return false;
  }
  return true;
}

void SceneBuilder::Occupy(const Eigen::Vector2d& xy, double radius) {
  footprints_.push_back({xy, radius});
}

double SceneBuilder::WallAt(int side, double s) const {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& w : walls) {
    if (w.side == side && s >= w.s0 - 0.5 && s <= w.s1 + 0.5) best = std::min(best, w.front);
  }
  return best;
}

SimLandmark& SceneBuilder::NewLandmark(const std::string& class_name, const std::string& subtype,
                                       double s) {
  SimLandmark l;
  l.id = static_cast<int>(scene.landmarks.size()) + 1;  // provisional; renumbered at the end
  l.class_name = class_name;
  l.subtype = subtype;
  l.s = s;
  scene.landmarks.push_back(std::move(l));
  return scene.landmarks.back();
}

int SceneBuilder::AddPart(SimLandmark& landmark, const Shape& shape, const std::string& role,
                          const Eigen::Vector3f& albedo, float reflectance,
                          std::uint16_t semantic_class, Pattern pattern) {
  Shape s = shape;
  s.surface = NewSurface(albedo, reflectance, semantic_class, pattern, landmark.id);
  const int index = AddShape(s);
  landmark.parts.push_back({index, role});
  return index;
}

void SimScene::BuildIndex() {
  bvh_ = Bvh(shapes);
  landmark_shapes_.clear();
  landmark_shape_index_.clear();
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    if (surfaces[static_cast<std::size_t>(shapes[i].surface)].landmark == 0) continue;
    landmark_shapes_.push_back(shapes[i]);
    landmark_shape_index_.push_back(static_cast<int>(i));
  }
  landmark_bvh_ = Bvh(landmark_shapes_);
}

RayHit SimScene::CastLandmarks(const Ray& ray, double t_min, double t_max) const {
  RayHit hit = landmark_bvh_.Cast(ray, t_min, t_max);
  if (hit.hit()) hit.shape = landmark_shape_index_[static_cast<std::size_t>(hit.shape)];
  return hit;
}

const SimLandmark* SimScene::FindLandmark(int id) const {
  // Ids are 1..N in order after GenerateScene.
  if (id >= 1 && id <= static_cast<int>(landmarks.size()) &&
      landmarks[static_cast<std::size_t>(id - 1)].id == id) {
    return &landmarks[static_cast<std::size_t>(id - 1)];
  }
  for (const auto& l : landmarks) {
    if (l.id == id) return &l;
  }
  return nullptr;
}

double SimScene::LandmarkSignedDistance(int id, const Eigen::Vector3d& world_point) const {
  const SimLandmark* landmark = FindLandmark(id);
  if (!landmark) throw std::out_of_range("no landmark with id " + std::to_string(id));
  double best = std::numeric_limits<double>::infinity();
  for (const auto& part : landmark->parts) {
    best = std::min(best, SignedDistance(shapes[static_cast<std::size_t>(part.shape)], world_point));
  }
  return best;
}

SimScene GenerateScene(const SceneOptions& options, std::uint64_t seed) {
  SimScene scene;
  scene.options = options;
  scene.seed = seed;
  scene.origin = {options.origin.latitude, options.origin.longitude, options.origin.altitude};
  {
    RandomStream r(Mix64(seed) ^ 0x57ee7ULL);
    const double bend_phase = r.Uniform(0.0, 2.0 * M_PI);
    const double elevation_phase = r.Uniform(0.0, 2.0 * M_PI);
    scene.street = StreetGeometry(options.street, bend_phase, elevation_phase);
  }
  SceneBuilder builder(scene, seed);
  AddGround(builder);
  builder.FinishGround();
  AddBuildingsAndFences(builder);
  AddTrees(builder);
  AddPoles(builder);
  AddCars(builder);
  AddBushes(builder);
  AddFootWeeds(builder);
  AddPoleClutter(builder);
  AddPedestrians(builder);

  // Number the landmarks along the street (stable for ties) and finish their geometry facts.
  std::vector<SimLandmark>& landmarks = scene.landmarks;
  std::stable_sort(landmarks.begin(), landmarks.end(),
                   [](const SimLandmark& a, const SimLandmark& b) { return a.s < b.s; });
  std::map<int, int> new_id;
  for (std::size_t i = 0; i < landmarks.size(); ++i) {
    new_id[landmarks[i].id] = static_cast<int>(i) + 1;
    landmarks[i].id = static_cast<int>(i) + 1;
  }
  for (auto& surface : scene.surfaces) {
    if (surface.landmark != 0) surface.landmark = new_id.at(surface.landmark);
  }
  for (auto& l : landmarks) {
    double top = -std::numeric_limits<double>::infinity();
    for (const auto& part : l.parts) {
      Eigen::Vector3d lo, hi;
      ShapeBounds(scene.shapes[static_cast<std::size_t>(part.shape)], lo, hi);
      top = std::max(top, hi.z());
    }
    l.height = top - l.base.z();
  }

  const double az = options.light.sun_azimuth * M_PI / 180.0;
  const double el = options.light.sun_elevation * M_PI / 180.0;
  scene.sun = Eigen::Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  scene.ambient = options.light.ambient;
  scene.BuildIndex();
  return scene;
}

}  // namespace landmarker::sim

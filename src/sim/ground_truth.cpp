#include "landmarker/sim/ground_truth.h"

#include "landmarker/core/atomic_file.h"
#include "landmarker/core/error.h"
#include "landmarker/geo/pose.h"
#include "landmarker/sim/scene.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <limits>
#include <stdexcept>

namespace landmarker::sim {
namespace {

using nlohmann::ordered_json;

ordered_json Vec(const Eigen::Vector3d& v) { return ordered_json::array({v.x(), v.y(), v.z()}); }
ordered_json Mat(const Eigen::Matrix3d& m) {
  ordered_json a = ordered_json::array();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) a.push_back(m(r, c));
  }
  return a;
}
ordered_json Geo(const GeoPoint& g) {
  return {{"latitude", g.latitude}, {"longitude", g.longitude}, {"altitude", g.altitude}};
}

const char* TypeName(ShapeType t) {
  switch (t) {
    case ShapeType::kTriangle: return "triangle";
    case ShapeType::kBox: return "box";
    case ShapeType::kCylinder: return "cylinder";
    case ShapeType::kEllipsoid: return "ellipsoid";
  }
  return "?";
}

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}
  [[noreturn]] void Fail(const std::string& what) const { throw InputError(source_, what); }
  const ordered_json& Get(const ordered_json& j, const char* key, const std::string& where) const {
    if (!j.is_object() || !j.contains(key)) Fail(fmt::format("{}: missing '{}'", where, key));
    return j.at(key);
  }
  double Number(const ordered_json& j, const char* key, const std::string& where) const {
    const auto& v = Get(j, key, where);
    if (!v.is_number()) Fail(fmt::format("{}: '{}' must be a number", where, key));
    return v.get<double>();
  }
  std::string String(const ordered_json& j, const char* key, const std::string& where) const {
    const auto& v = Get(j, key, where);
    if (!v.is_string()) Fail(fmt::format("{}: '{}' must be a string", where, key));
    return v.get<std::string>();
  }
  template <int N>
  Eigen::Matrix<double, N, 1> Numbers(const ordered_json& j, const char* key, const std::string& where) const {
    const auto& v = Get(j, key, where);
    if (!v.is_array() || v.size() != static_cast<std::size_t>(N)) {
      Fail(fmt::format("{}: '{}' must be a list of {} numbers", where, key, N));
    }
    Eigen::Matrix<double, N, 1> out;
    for (int i = 0; i < N; ++i) {
      if (!v[static_cast<std::size_t>(i)].is_number()) Fail(fmt::format("{}: '{}' must hold numbers", where, key));
      out[i] = v[static_cast<std::size_t>(i)].get<double>();
    }
    return out;
  }
  Eigen::Matrix3d Rotation(const ordered_json& j, const char* key, const std::string& where) const {
    const Eigen::Matrix<double, 9, 1> v = Numbers<9>(j, key, where);
    Eigen::Matrix3d m;
    m << v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8];
    if (!IsRotation(m, 1e-6)) Fail(fmt::format("{}: '{}' is not a rotation", where, key));
    return m;
  }
  GeoPoint GeoOf(const ordered_json& j, const char* key, const std::string& where) const {
    const auto& g = Get(j, key, where);
    return {Number(g, "latitude", key), Number(g, "longitude", key), Number(g, "altitude", key)};
  }

 private:
  std::string source_;
};

}  // namespace

const GroundTruthLandmark* LandmarkGeometry::Find(int id) const {
  for (const auto& l : landmarks) {
    if (l.id == id) return &l;
  }
  return nullptr;
}

Eigen::Isometry3d MapFromWorld(const GeoPoint& world_origin, const GeoPoint& map_origin) {
  auto f = [&](const Eigen::Vector3d& p) {
    return EnuFromGeodetic(map_origin, GeodeticFromEnu(world_origin, p));
  };
  constexpr double kArm = 1000.0;  // [m] long arms make the rotation exact to ~1e-12
  const Eigen::Vector3d t = f(Eigen::Vector3d::Zero());
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i) r.col(i) = (f(kArm * Eigen::Vector3d::Unit(i)) - t) / kArm;
  return MakeIsometry(NearestRotation(r), t);
}

Shape TransformShape(const Shape& shape, const Eigen::Isometry3d& tf) {
  Shape s = shape;
  s.p0 = tf * shape.p0;
  s.p1 = tf * shape.p1;
  s.p2 = tf * shape.p2;
  s.rotation = tf.linear() * shape.rotation;
  return s;
}

LandmarkGeometry LandmarkGeometryInMap(const SimScene& scene, const GeoPoint& map_origin) {
  LandmarkGeometry g;
  g.origin = map_origin;
  g.scene_origin = scene.origin;
  g.map_from_world = MapFromWorld(scene.origin, map_origin);
  for (const auto& l : scene.landmarks) {
    GroundTruthLandmark m;
    m.id = l.id;
    m.class_name = l.class_name;
    m.subtype = l.subtype;
    m.base = g.map_from_world * l.base;
    m.height = l.height;
    m.diameter = l.diameter;
    for (const auto& part : l.parts) {
      m.parts.push_back({part.role, TransformShape(scene.shapes[static_cast<std::size_t>(part.shape)],
                                                   g.map_from_world)});
    }
    g.landmarks.push_back(std::move(m));
  }
  return g;
}

std::string LandmarkGeometryToJson(const LandmarkGeometry& g) {
  ordered_json root;
  root["frame"] = "map";
  root["origin"] = Geo(g.origin);
  root["scene_origin"] = Geo(g.scene_origin);
  root["note"] =
      "Exact landmark primitives in the map frame (ENU at origin). cylinder: capped, bottom/top "
      "cap centres + radius; box: centre, rotation (row-major, map_from_box), half_size; "
      "ellipsoid: centre, rotation (row-major, map_from_local), semi_axes. Metres.";
  ordered_json list = ordered_json::array();
  for (const auto& l : g.landmarks) {
    ordered_json j = {{"id", l.id},         {"class", l.class_name},  {"subtype", l.subtype},
                      {"base", Vec(l.base)}, {"height", l.height},      {"diameter", l.diameter}};
    ordered_json parts = ordered_json::array();
    for (const auto& p : l.parts) {
      ordered_json pj = {{"role", p.role}, {"type", TypeName(p.shape.type)}};
      switch (p.shape.type) {
        case ShapeType::kCylinder:
          pj["bottom"] = Vec(p.shape.p0);
          pj["top"] = Vec(p.shape.p1);
          pj["radius"] = p.shape.extent.x();
          break;
        case ShapeType::kBox:
          pj["center"] = Vec(p.shape.p0);
          pj["rotation"] = Mat(p.shape.rotation);
          pj["half_size"] = Vec(p.shape.extent);
          break;
        case ShapeType::kEllipsoid:
          pj["center"] = Vec(p.shape.p0);
          pj["rotation"] = Mat(p.shape.rotation);
          pj["semi_axes"] = Vec(p.shape.extent);
          break;
        case ShapeType::kTriangle:
          pj["vertices"] = {Vec(p.shape.p0), Vec(p.shape.p1), Vec(p.shape.p2)};
          break;
      }
      parts.push_back(std::move(pj));
    }
    j["parts"] = std::move(parts);
    list.push_back(std::move(j));
  }
  root["landmarks"] = std::move(list);
  return root.dump(1) + "\n";
}

LandmarkGeometry ReadLandmarkGeometry(const std::filesystem::path& path) {
  const Reader rd(path.string());
  ordered_json root;
  try {
    root = ordered_json::parse(ReadFileToString(path));
  } catch (const ordered_json::exception& e) {
    rd.Fail(fmt::format("not valid JSON ({})", e.what()));
  }
  LandmarkGeometry g;
  g.origin = rd.GeoOf(root, "origin", "top level");
  g.scene_origin = rd.GeoOf(root, "scene_origin", "top level");
  g.map_from_world = MapFromWorld(g.scene_origin, g.origin);
  const auto& list = rd.Get(root, "landmarks", "top level");
  if (!list.is_array()) rd.Fail("'landmarks' must be a list");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const auto& j = list[i];
    const std::string where = fmt::format("landmarks[{}]", i);
    GroundTruthLandmark l;
    l.id = static_cast<int>(rd.Number(j, "id", where));
    l.class_name = rd.String(j, "class", where);
    l.subtype = rd.String(j, "subtype", where);
    l.base = rd.Numbers<3>(j, "base", where);
    l.height = rd.Number(j, "height", where);
    l.diameter = rd.Number(j, "diameter", where);
    const auto& parts = rd.Get(j, "parts", where);
    if (!parts.is_array()) rd.Fail(where + ": 'parts' must be a list");
    for (std::size_t k = 0; k < parts.size(); ++k) {
      const auto& pj = parts[k];
      const std::string pw = fmt::format("{}.parts[{}]", where, k);
      const std::string type = rd.String(pj, "type", pw);
      GroundTruthPart part;
      part.role = rd.String(pj, "role", pw);
      if (type == "cylinder") {
        part.shape = MakeCylinder(rd.Numbers<3>(pj, "bottom", pw), rd.Numbers<3>(pj, "top", pw),
                                  rd.Number(pj, "radius", pw), 0);
      } else if (type == "box") {
        part.shape = MakeBox(rd.Numbers<3>(pj, "center", pw), rd.Rotation(pj, "rotation", pw),
                             rd.Numbers<3>(pj, "half_size", pw), 0);
      } else if (type == "ellipsoid") {
        part.shape = MakeEllipsoid(rd.Numbers<3>(pj, "center", pw), rd.Rotation(pj, "rotation", pw),
                                   rd.Numbers<3>(pj, "semi_axes", pw), 0);
      } else {
        rd.Fail(fmt::format("{}: unknown type '{}'", pw, type));
      }
      l.parts.push_back(std::move(part));
    }
    g.landmarks.push_back(std::move(l));
  }
  return g;
}

double SignedDistanceToLandmark(const LandmarkGeometry& geometry, int landmark_id,
                                const Eigen::Vector3d& p_map) {
  const GroundTruthLandmark* l = geometry.Find(landmark_id);
  if (!l) throw std::out_of_range(fmt::format("no ground-truth landmark with id {}", landmark_id));
  double best = std::numeric_limits<double>::infinity();
  for (const auto& part : l->parts) best = std::min(best, SignedDistance(part.shape, p_map));
  return best;
}

double DistanceToLandmarkSurface(const LandmarkGeometry& geometry, int landmark_id,
                                 const Eigen::Vector3d& p_map) {
  return std::abs(SignedDistanceToLandmark(geometry, landmark_id, p_map));
}

double DistanceToLandmarkSurface(const SimScene& scene, const GeoPoint& map_origin, int landmark_id,
                                 const Eigen::Vector3d& p_map) {
  const Eigen::Isometry3d world_from_map = MapFromWorld(scene.origin, map_origin).inverse();
  return std::abs(scene.LandmarkSignedDistance(landmark_id, world_from_map * p_map));
}

DriveGroundTruth ReadDriveGroundTruth(const std::filesystem::path& output_dir) {
  DriveGroundTruth gt;
  const auto folder = output_dir / "ground_truth";
  gt.observed = ReadLandmarksJson(folder / "landmarks.json");
  gt.all = ReadLandmarksJson(folder / "landmarks_all.json");
  gt.geometry = ReadLandmarkGeometry(folder / "objects.json");
  return gt;
}

}  // namespace landmarker::sim

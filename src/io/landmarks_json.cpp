#include "landmarker/io/landmarks_json.h"

#include "landmarker/core/atomic_file.h"
#include "landmarker/core/error.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <set>

namespace landmarker {
namespace {

using nlohmann::json;

Eigen::Vector3d ParseVector(const json& j, const std::string& source, const std::string& what) {
  if (!j.is_array() || j.size() != 3) {
    throw InputError(source, fmt::format("{} must be a list of 3 numbers", what));
  }
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    if (!j[static_cast<std::size_t>(i)].is_number()) {
      throw InputError(source, fmt::format("{} must be a list of 3 numbers", what));
    }
    v[i] = j[static_cast<std::size_t>(i)].get<double>();
    if (!std::isfinite(v[i])) throw InputError(source, fmt::format("{} is not finite", what));
  }
  return v;
}

double ParseNumber(const json& object, const char* key, double fallback, const std::string& source,
                   const std::string& where) {
  if (!object.contains(key)) return fallback;
  const json& j = object.at(key);
  if (!j.is_number() || !std::isfinite(j.get<double>())) {
    throw InputError(source, fmt::format("{}: '{}' must be a finite number", where, key));
  }
  return j.get<double>();
}

// An integer-valued number in [lo, hi] (a double outside int's range cannot be cast safely).
int ParseInt(const json& object, const char* key, int fallback, int lo, int hi,
             const std::string& source, const std::string& where) {
  const double x = ParseNumber(object, key, fallback, source, where);
  if (x < lo || x > hi || x != std::floor(x)) {
    throw InputError(source, fmt::format("{}: '{}' must be an integer in [{}, {}]", where, key, lo, hi));
  }
  return static_cast<int>(x);
}

json VectorJson(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

}  // namespace

LandmarkSet ParseLandmarksJson(const std::string& text, const std::string& source) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::exception& e) {
    throw InputError(source, fmt::format("not valid JSON ({})", e.what()));
  }
  if (!root.is_object()) throw InputError(source, "the top level must be an object");
  if (!root.contains("landmarks") || !root["landmarks"].is_array()) {
    throw InputError(source, "missing the 'landmarks' list");
  }
  LandmarkSet set;
  if (root.contains("frame")) {
    if (!root["frame"].is_string()) throw InputError(source, "'frame' must be a string");
    set.frame = root["frame"].get<std::string>();
  }
  if (root.contains("origin") && !root["origin"].is_null()) {
    const json& o = root["origin"];
    if (!o.is_object()) throw InputError(source, "'origin' must be an object");
    GeoPoint g;
    g.latitude = ParseNumber(o, "latitude", NAN, source, "origin");
    g.longitude = ParseNumber(o, "longitude", NAN, source, "origin");
    g.altitude = ParseNumber(o, "altitude", 0.0, source, "origin");
    if (std::isnan(g.latitude) || std::isnan(g.longitude)) {
      throw InputError(source, "origin needs 'latitude' and 'longitude'");
    }
    if (std::abs(g.latitude) > 90.0 || std::abs(g.longitude) > 180.0) {
      throw InputError(source, "origin latitude/longitude out of range");
    }
    set.origin = g;
  }
  if (root.contains("map_offset")) set.map_offset = ParseVector(root["map_offset"], source, "'map_offset'");

  std::set<int> ids;
  int next_id = 1;
  for (std::size_t i = 0; i < root["landmarks"].size(); ++i) {
    const json& j = root["landmarks"][i];
    const std::string where = fmt::format("landmarks[{}]", i);
    if (!j.is_object()) throw InputError(source, where + " must be an object");
    Landmark l;
    if (j.contains("id")) {
      if (!j["id"].is_number_integer() || j["id"].get<long long>() < 1 || j["id"].get<long long>() > 1 << 30) {
        throw InputError(source, where + ": 'id' must be an integer >= 1");
      }
      l.id = j["id"].get<int>();
    } else {
      while (ids.count(next_id)) ++next_id;
      l.id = next_id;
    }
    if (!ids.insert(l.id).second) throw InputError(source, fmt::format("{}: duplicate id {}", where, l.id));
    if (!j.contains("class") || !j["class"].is_string() || j["class"].get<std::string>().empty()) {
      throw InputError(source, where + ": missing 'class' (a non-empty string)");
    }
    l.class_name = j["class"].get<std::string>();
    if (j.contains("subtype") && j["subtype"].is_string()) l.subtype = j["subtype"].get<std::string>();
    if (!j.contains("centroid")) throw InputError(source, where + ": missing 'centroid'");
    l.centroid = ParseVector(j["centroid"], source, where + ".centroid");
    l.base = j.contains("base") ? ParseVector(j["base"], source, where + ".base") : l.centroid;
    l.score = ParseNumber(j, "score", 1.0, source, where);
    l.height = ParseNumber(j, "height", 0.0, source, where);
    l.diameter = ParseNumber(j, "diameter", 0.0, source, where);
    l.num_points = ParseInt(j, "num_points", 0, 0, 1 << 30, source, where);
    l.cluster_id = ParseInt(j, "cluster_id", -1, -1, 1 << 30, source, where);
    set.landmarks.push_back(std::move(l));
  }
  return set;
}

std::string LandmarksToJson(const LandmarkSet& set) {
  json root;
  root["frame"] = set.frame;
  if (set.origin) {
    root["origin"] = {{"latitude", set.origin->latitude},
                      {"longitude", set.origin->longitude},
                      {"altitude", set.origin->altitude}};
  }
  if (!set.map_offset.isZero()) root["map_offset"] = VectorJson(set.map_offset);
  root["landmarks"] = json::array();
  for (const auto& l : set.landmarks) {
    json j = {{"id", l.id},           {"class", l.class_name},         {"score", l.score},
              {"centroid", VectorJson(l.centroid)}, {"base", VectorJson(l.base)},
              {"height", l.height},   {"diameter", l.diameter},        {"num_points", l.num_points}};
    if (!l.subtype.empty()) j["subtype"] = l.subtype;
    if (l.cluster_id >= 0) j["cluster_id"] = l.cluster_id;
    root["landmarks"].push_back(std::move(j));
  }
  return root.dump(1) + "\n";
}

LandmarkSet ReadLandmarksJson(const std::filesystem::path& path) {
  return ParseLandmarksJson(ReadFileToString(path), path.string());
}

void WriteLandmarksJson(const std::filesystem::path& path, const LandmarkSet& set) {
  WriteFileAtomic(path, LandmarksToJson(set));
}

}  // namespace landmarker

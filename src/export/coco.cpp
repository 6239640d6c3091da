#include "landmarker/export/coco.h"

#include "landmarker/core/atomic_file.h"
#include "landmarker/core/error.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <type_traits>

namespace landmarker {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

ordered_json AnnotationJson(const CocoAnnotation& a) {
  ordered_json j;
  j["id"] = a.id;
  j["image_id"] = a.image_id;
  j["category_id"] = a.category_id;
  j["bbox"] = {a.bbox.x, a.bbox.y, a.bbox.w, a.bbox.h};
  j["area"] = a.area;
  j["iscrowd"] = a.iscrowd;
  if (a.rle) {
    j["segmentation"] = {{"size", {a.rle->height, a.rle->width}}, {"counts", RleToString(*a.rle)}};
  } else {
    ordered_json polygons = ordered_json::array();
    for (const auto& p : a.polygons) {
      ordered_json flat = ordered_json::array();
      for (double v : p) {
        // Integral corners are written as integers: shorter files, same values.
        if (v == std::floor(v) && std::abs(v) < 1e9) {
          flat.push_back(static_cast<long long>(v));
        } else {
          flat.push_back(v);
        }
      }
      polygons.push_back(std::move(flat));
    }
    j["segmentation"] = std::move(polygons);
  }
  j["landmark_id"] = a.landmark_id;
  j["score"] = a.score;
  j["distance_m"] = a.distance_m;
  j["visible_fraction"] = a.visible_fraction;
  j["truncated"] = a.truncated;
  if (a.top_seen) j["top_seen"] = *a.top_seen;
  return j;
}

// An integer field given as a float must be a whole number the type holds: nlohmann converts
// 1e94 to an integer without a check (undefined behaviour; found by the coco fuzzer).
template <class T>
bool FitsInteger(const json& value) {
  if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
    if (!value.is_number_float()) return true;
    const double x = value.get<double>();
    const double lo = static_cast<double>(std::numeric_limits<T>::lowest());
    const double hi = std::ldexp(1.0, std::numeric_limits<T>::digits);  // one past the largest
    return std::isfinite(x) && x == std::trunc(x) && x >= lo && x < hi;
  }
  return true;
}

template <class T>
T Get(const json& object, const char* key, const std::string& source, const std::string& where) {
  if (!object.contains(key)) throw InputError(source, fmt::format("{}: missing '{}'", where, key));
  if (!FitsInteger<T>(object.at(key))) {
    throw InputError(source, fmt::format("{}: '{}' is not an integer in range", where, key));
  }
  try {
    return object.at(key).get<T>();
  } catch (const json::exception&) {
    throw InputError(source, fmt::format("{}: '{}' has the wrong type", where, key));
  }
}

template <class T>
T GetOr(const json& object, const char* key, T fallback) {
  if (!object.contains(key) || object.at(key).is_null()) return fallback;
  if (!FitsInteger<T>(object.at(key))) return fallback;
  try {
    return object.at(key).get<T>();
  } catch (const json::exception&) {
    return fallback;
  }
}

}  // namespace

void SetAnnotationMask(CocoAnnotation& annotation, const BinaryMask& mask, MaskFormat format) {
  annotation.bbox = mask.Box();
  annotation.area = mask.Area();
  annotation.polygons.clear();
  annotation.rle.reset();
  if (format == MaskFormat::kRle) {
    annotation.rle = EncodeRle(mask);
  } else {
    annotation.polygons = MaskToPolygons(mask);
  }
}

std::string CocoToJson(const CocoDataset& d) {
  ordered_json root;
  ordered_json info = {{"description", d.description}, {"version", d.version},
                       {"contributor", "landmarker"}, {"url", ""}};
  info["year"] = d.date_created.size() >= 4 ? std::stoi(d.date_created.substr(0, 4)) : 0;
  info["date_created"] = d.date_created;
  if (!d.image_root.empty()) info["image_root"] = d.image_root;
  root["info"] = std::move(info);
  root["licenses"] = ordered_json::array();
  ordered_json images = ordered_json::array();
  for (const auto& im : d.images) {
    ordered_json j;
    j["id"] = im.id;
    j["file_name"] = im.file_name;
    j["width"] = im.width;
    j["height"] = im.height;
    j["sequence"] = im.sequence;
    j["frame"] = im.frame;
    j["camera"] = im.camera;
    j["timestamp_ns"] = im.timestamp_ns;
    images.push_back(std::move(j));
  }
  root["images"] = std::move(images);
  ordered_json annotations = ordered_json::array();
  for (const auto& a : d.annotations) annotations.push_back(AnnotationJson(a));
  root["annotations"] = std::move(annotations);
  ordered_json categories = ordered_json::array();
  for (const auto& c : d.categories) {
    categories.push_back({{"id", c.id}, {"name", c.name}, {"supercategory", c.supercategory}});
  }
  root["categories"] = std::move(categories);
  return root.dump() + "\n";
}

void WriteCoco(const std::filesystem::path& path, const CocoDataset& dataset) {
  WriteFileAtomic(path, CocoToJson(dataset));
}

CocoDataset ParseCoco(const std::string& text, const std::string& source) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::exception& e) {
    throw InputError(source, fmt::format("not valid JSON ({})", e.what()));
  }
  if (!root.is_object()) throw InputError(source, "the top level must be an object");
  for (const char* key : {"images", "annotations", "categories"}) {
    if (!root.contains(key) || !root[key].is_array()) {
      throw InputError(source, fmt::format("missing the '{}' list", key));
    }
  }
  CocoDataset d;
  if (root.contains("info") && root["info"].is_object()) {
    d.description = GetOr<std::string>(root["info"], "description", "");
    d.version = GetOr<std::string>(root["info"], "version", "");
    d.date_created = GetOr<std::string>(root["info"], "date_created", "");
    d.image_root = GetOr<std::string>(root["info"], "image_root", "");
  }
  std::set<int> category_ids;
  for (std::size_t i = 0; i < root["categories"].size(); ++i) {
    const json& j = root["categories"][i];
    const std::string where = fmt::format("categories[{}]", i);
    CocoCategory c;
    c.id = Get<int>(j, "id", source, where);
    c.name = Get<std::string>(j, "name", source, where);
    c.supercategory = GetOr<std::string>(j, "supercategory", "");
    if (c.id < 1 || !category_ids.insert(c.id).second) {
      throw InputError(source, fmt::format("{}: id {} is not >= 1 or not unique", where, c.id));
    }
    d.categories.push_back(std::move(c));
  }
  std::map<std::int64_t, std::pair<int, int>> image_sizes;
  for (std::size_t i = 0; i < root["images"].size(); ++i) {
    const json& j = root["images"][i];
    const std::string where = fmt::format("images[{}]", i);
    CocoImage im;
    im.id = Get<std::int64_t>(j, "id", source, where);
    im.file_name = Get<std::string>(j, "file_name", source, where);
    im.width = Get<int>(j, "width", source, where);
    im.height = Get<int>(j, "height", source, where);
    im.sequence = GetOr<std::string>(j, "sequence", "");
    im.frame = GetOr<int>(j, "frame", -1);
    im.camera = GetOr<std::string>(j, "camera", "");
    im.timestamp_ns = GetOr<std::int64_t>(j, "timestamp_ns", 0);
    if (im.width <= 0 || im.height <= 0) throw InputError(source, where + ": width/height must be > 0");
    if (!image_sizes.emplace(im.id, std::make_pair(im.width, im.height)).second) {
      throw InputError(source, fmt::format("{}: duplicate image id {}", where, im.id));
    }
    d.images.push_back(std::move(im));
  }
  std::set<std::int64_t> annotation_ids;
  for (std::size_t i = 0; i < root["annotations"].size(); ++i) {
    const json& j = root["annotations"][i];
    const std::string where = fmt::format("annotations[{}]", i);
    CocoAnnotation a;
    a.id = Get<std::int64_t>(j, "id", source, where);
    a.image_id = Get<std::int64_t>(j, "image_id", source, where);
    a.category_id = Get<int>(j, "category_id", source, where);
    if (!annotation_ids.insert(a.id).second) {
      throw InputError(source, fmt::format("{}: duplicate annotation id {}", where, a.id));
    }
    const auto size = image_sizes.find(a.image_id);
    if (size == image_sizes.end()) {
      throw InputError(source, fmt::format("{}: image_id {} is not in images", where, a.image_id));
    }
    if (!category_ids.count(a.category_id)) {
      throw InputError(source, fmt::format("{}: category_id {} is not in categories", where, a.category_id));
    }
    const auto bbox = Get<std::vector<double>>(j, "bbox", source, where);
    if (bbox.size() != 4) throw InputError(source, where + ": bbox must have 4 numbers");
    a.bbox = {static_cast<int>(std::lround(bbox[0])), static_cast<int>(std::lround(bbox[1])),
              static_cast<int>(std::lround(bbox[2])), static_cast<int>(std::lround(bbox[3]))};
    a.area = static_cast<std::int64_t>(std::llround(Get<double>(j, "area", source, where)));
    a.iscrowd = GetOr<int>(j, "iscrowd", 0);
    if (j.contains("segmentation")) {
      const json& s = j["segmentation"];
      if (s.is_object()) {
        const auto hw = Get<std::vector<int>>(s, "size", source, where + ".segmentation");
        if (hw.size() != 2) throw InputError(source, where + ": segmentation.size must be [h, w]");
        if (!s.contains("counts") || !s["counts"].is_string()) {
          throw InputError(source, where + ": only compressed RLE (counts string) is supported");
        }
        a.rle = RleFromString(s["counts"].get<std::string>(), hw[0], hw[1], source + " " + where);
      } else if (s.is_array()) {
        for (const auto& p : s) {
          if (!p.is_array() || p.size() < 6 || p.size() % 2) {
            throw InputError(source, where + ": each polygon needs >= 3 x,y pairs");
          }
          auto flat = p.get<std::vector<double>>();
          if (!AllWithinPolygonRange(flat)) {
            throw InputError(source, where + fmt::format(": a polygon coordinate is not a finite "
                                                         "number within +-{:g} px",
                                                         kMaxPolygonCoordinate));
          }
          a.polygons.push_back(std::move(flat));
        }
      }
    }
    a.landmark_id = GetOr<int>(j, "landmark_id", 0);
    a.score = GetOr<double>(j, "score", 1.0);
    a.distance_m = GetOr<double>(j, "distance_m", 0.0);
    a.visible_fraction = GetOr<double>(j, "visible_fraction", 1.0);
    a.truncated = GetOr<bool>(j, "truncated", false);
    if (j.contains("top_seen") && j.at("top_seen").is_boolean()) a.top_seen = j.at("top_seen").get<bool>();
    d.annotations.push_back(std::move(a));
  }
  return d;
}

CocoDataset ReadCoco(const std::filesystem::path& path) {
  return ParseCoco(ReadFileToString(path), path.string());
}

BinaryMask AnnotationMask(const CocoAnnotation& a, int width, int height) {
  if (a.rle) return DecodeRle(*a.rle);
  return PolygonsToMask(a.polygons, width, height);
}

}  // namespace landmarker

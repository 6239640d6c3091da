#include "landmarker/dataset/rig.h"

#include "landmarker/core/atomic_file.h"
#include "landmarker/core/error.h"
#include "landmarker/core/log.h"
#include "landmarker/dataset/calib_file.h"
#include "landmarker/dataset/frame_range.h"
#include "landmarker/dataset/timestamps.h"
#include "landmarker/geo/ins_pose.h"
#include "landmarker/geo/pose.h"
#include "reader_util.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

namespace landmarker {
namespace fs = std::filesystem;
namespace {

// Error context: the rig file's name; keys are dotted paths ("cameras[0].K").
struct Rig {
  std::string file;
  fs::path base;  // folder that relative data paths start from

  Error Bad(const std::string& key, const std::string& problem) const {
    return InputError(file, key.empty() ? problem : fmt::format("{}: {}", key, problem));
  }
};

void CheckKeys(const Rig& rig, const YAML::Node& node, const std::string& key,
               const std::set<std::string>& allowed) {
  if (!node.IsMap()) throw rig.Bad(key, "expected a mapping");
  for (const auto& item : node) {
    const std::string name = item.first.as<std::string>();
    if (!allowed.count(name)) {
      throw rig.Bad(key.empty() ? name : key + "." + name,
                    fmt::format("unknown key (allowed: {})", fmt::join(allowed, ", ")));
    }
  }
}

std::string Join(const std::string& key, const std::string& child) {
  return key.empty() ? child : key + "." + child;
}

YAML::Node Require(const Rig& rig, const YAML::Node& node, const std::string& key,
                   const std::string& child) {
  const YAML::Node v = node[child];
  if (!v) throw rig.Bad(Join(key, child), "required key is missing");
  return v;
}

std::string String(const Rig& rig, const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar()) throw rig.Bad(key, "expected a string");
  return node.as<std::string>();
}

double Number(const Rig& rig, const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar()) throw rig.Bad(key, "expected a number");
  const std::string text = node.as<std::string>();
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(x)) {
    throw rig.Bad(key, fmt::format("'{}' is not a number", text));
  }
  return x;
}

std::int64_t Integer(const Rig& rig, const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar()) throw rig.Bad(key, "expected an integer");
  const auto v = ParseNanoseconds(node.as<std::string>());
  if (!v) throw rig.Bad(key, fmt::format("'{}' is not an integer", node.as<std::string>()));
  return *v;
}

// Numbers of a flat or nested sequence, row by row.
std::vector<double> Numbers(const Rig& rig, const YAML::Node& node, const std::string& key) {
  std::vector<double> out;
  if (!node.IsSequence()) throw rig.Bad(key, "expected a list of numbers");
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node item = node[i];
    if (item.IsSequence()) {
      for (std::size_t j = 0; j < item.size(); ++j) {
        out.push_back(Number(rig, item[j], fmt::format("{}[{}][{}]", key, i, j)));
      }
    } else {
      out.push_back(Number(rig, item, fmt::format("{}[{}]", key, i)));
    }
  }
  return out;
}

std::vector<double> SizedNumbers(const Rig& rig, const YAML::Node& node, const std::string& key,
                                 std::initializer_list<std::size_t> sizes, const char* what) {
  auto v = Numbers(rig, node, key);
  if (std::find(sizes.begin(), sizes.end(), v.size()) == sizes.end()) {
    throw rig.Bad(key, fmt::format("expected {}, got {} numbers", what, v.size()));
  }
  return v;
}

// 4x4 / 3x4 row-major matrix, or {rotation: 3x3 | quaternion: [qx qy qz qw], translation}.
Eigen::Isometry3d Transform(const Rig& rig, const YAML::Node& node, const std::string& key) {
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
  if (node.IsMap()) {
    CheckKeys(rig, node, key, {"rotation", "quaternion", "translation"});
    const auto tv = SizedNumbers(rig, Require(rig, node, key, "translation"), key + ".translation",
                                 {3}, "3 numbers [x, y, z]");
    t = {tv[0], tv[1], tv[2]};
    if (node["rotation"] && node["quaternion"])
      throw rig.Bad(key, "give rotation or quaternion, not both");
    if (node["quaternion"]) {
      const auto q = SizedNumbers(rig, node["quaternion"], key + ".quaternion", {4},
                                  "4 numbers [qx, qy, qz, qw]");
      const Eigen::Quaterniond quat(q[3], q[0], q[1], q[2]);
      if (std::abs(quat.norm() - 1.0) > 1e-3) {
        throw rig.Bad(key + ".quaternion",
                      fmt::format("not a unit quaternion (norm {:.6f})", quat.norm()));
      }
      R = quat.normalized().toRotationMatrix();
    } else {
      const auto r = SizedNumbers(rig, Require(rig, node, key, "rotation"), key + ".rotation", {9},
                                  "a 3x3 matrix (9 numbers)");
      R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r.data());
    }
  } else {
    const auto m = SizedNumbers(rig, node, key, {12, 16}, "a 4x4 or 3x4 matrix (16 or 12 numbers)");
    const Eigen::Matrix<double, 3, 4> M =
        Eigen::Map<const Eigen::Matrix<double, 3, 4, Eigen::RowMajor>>(m.data());
    if (m.size() == 16 && (std::abs(m[12]) > 1e-9 || std::abs(m[13]) > 1e-9 ||
                           std::abs(m[14]) > 1e-9 || std::abs(m[15] - 1.0) > 1e-9)) {
      throw rig.Bad(key, "last row of a 4x4 transform must be [0, 0, 0, 1]");
    }
    R = M.leftCols<3>();
    t = M.col(3);
  }
  return MakeIsometry(CheckedRotation(R, rig.file, key), t);
}

fs::path DataPath(const Rig& rig, const std::string& text, const std::string& key) {
  const fs::path p = ExpandVariables(text, rig.file, key);
  return p.is_absolute() ? p : (rig.base / p).lexically_normal();
}

bool Matches(const std::string& pattern, const std::string& name) {
  // '*' any run, '?' one character; iterative with backtracking to the last star (linear-ish).
  std::size_t p = 0, n = 0, star = std::string::npos, mark = 0;
  while (n < name.size()) {
    if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == name[n])) {
      ++p, ++n;
    } else if (p < pattern.size() && pattern[p] == '*') {
      star = p++, mark = n;
    } else if (star != std::string::npos) {
      p = star + 1, n = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

struct Entry {
  fs::path path;
  std::optional<std::int64_t> stamp_ns;
};

// Files of a folder (or a pattern in the last path component), sorted by name.
std::vector<fs::path> ListFiles(const fs::path& folder, const std::string& pattern,
                                const std::set<std::string>& extensions) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder, ec)) {
    if (!e.is_regular_file()) continue;
    const std::string name = e.path().filename().string();
    if (!pattern.empty()) {
      if (Matches(pattern, name)) files.push_back(e.path());
      continue;
    }
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    if (extensions.count(ext)) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// The trailing digit run of a file name (before the extensions) in `unit`, as ns.
std::optional<std::int64_t> StampFromName(const fs::path& path, const std::string& unit) {
  std::string stem = path.filename().string();
  stem = stem.substr(0, stem.find('.'));
  std::size_t end = stem.size();
  std::size_t begin = end;
  while (begin > 0 && std::isdigit(static_cast<unsigned char>(stem[begin - 1]))) --begin;
  if (begin == end || end - begin > 19) return std::nullopt;
  const auto v = ParseNanoseconds(stem.substr(begin, end - begin));
  if (!v) return std::nullopt;
  const std::int64_t scale = unit == "s"    ? 1'000'000'000
                             : unit == "ms" ? 1'000'000
                             : unit == "us" ? 1'000
                                            : 1;
  if (*v > std::numeric_limits<std::int64_t>::max() / scale) return std::nullopt;
  return *v * scale;
}

// A stream's files and stamps from `block[source_key]` plus timestamps/stamp_from_filename.
std::vector<Entry> ReadEntries(const Rig& rig, const YAML::Node& block, const std::string& key,
                               const std::string& source_key,
                               const std::set<std::string>& extensions) {
  const std::string skey = Join(key, source_key);
  const YAML::Node source = Require(rig, block, key, source_key);
  std::vector<Entry> entries;
  if (source.IsScalar()) {
    const std::string text = source.as<std::string>();
    const fs::path p = DataPath(rig, text, skey);
    const std::string last = p.filename().string();
    if (last.find_first_of("*?") != std::string::npos) {
      for (auto& f : ListFiles(p.parent_path(), last, extensions)) entries.push_back({f, {}});
      if (entries.empty()) throw rig.Bad(skey, fmt::format("no file matches {}", p.string()));
    } else if (fs::is_directory(p)) {
      for (auto& f : ListFiles(p, "", extensions)) entries.push_back({f, {}});
      if (entries.empty())
        throw rig.Bad(skey,
                      fmt::format("no {} files in {}", fmt::join(extensions, "/"), p.string()));
    } else {
      entries.push_back({p, {}});
    }
  } else if (source.IsSequence()) {
    for (std::size_t i = 0; i < source.size(); ++i) {
      const std::string ikey = fmt::format("{}[{}]", skey, i);
      const YAML::Node item = source[i];
      if (item.IsScalar()) {
        entries.push_back({DataPath(rig, item.as<std::string>(), ikey), {}});
        continue;
      }
      CheckKeys(rig, item, ikey, {"path", "stamp_ns", "stamp"});
      Entry e{DataPath(rig, String(rig, Require(rig, item, ikey, "path"), ikey + ".path"),
                       ikey + ".path"),
              {}};
      if (item["stamp_ns"]) e.stamp_ns = Integer(rig, item["stamp_ns"], ikey + ".stamp_ns");
      if (item["stamp"]) {
        e.stamp_ns =
            ParseTimestamp(String(rig, item["stamp"], ikey + ".stamp"), TimestampFormat::kAuto);
        if (!e.stamp_ns) throw rig.Bad(ikey + ".stamp", "not a timestamp");
      }
      entries.push_back(std::move(e));
    }
  } else {
    throw rig.Bad(skey, "expected a path, a pattern or a list of paths");
  }
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (!fs::is_regular_file(entries[i].path)) {
      throw rig.Bad(skey, fmt::format("file not found: {}", entries[i].path.string()));
    }
  }
  if (block["timestamps"]) {
    const fs::path file = DataPath(rig, String(rig, block["timestamps"], Join(key, "timestamps")),
                                   Join(key, "timestamps"));
    const auto stamps = ReadTimestampFile(file);
    if (stamps.size() != entries.size()) {
      throw rig.Bad(Join(key, "timestamps"),
                    fmt::format("{} has {} lines for {} files", file.string(), stamps.size(),
                                entries.size()));
    }
    for (std::size_t i = 0; i < entries.size(); ++i) entries[i].stamp_ns = stamps[i];
  }
  if (block["stamp_from_filename"]) {
    const std::string ukey = Join(key, "stamp_from_filename");
    const std::string unit = String(rig, block["stamp_from_filename"], ukey);
    if (unit != "s" && unit != "ms" && unit != "us" && unit != "ns")
      throw rig.Bad(ukey, "must be s, ms, us or ns");
    for (auto& e : entries) {
      e.stamp_ns = StampFromName(e.path, unit);
      if (!e.stamp_ns)
        throw rig.Bad(ukey, fmt::format("no timestamp digits in {}", e.path.filename().string()));
    }
  }
  return entries;
}

CameraModel ReadCamera(const Rig& rig, const YAML::Node& node, const std::string& key) {
  CheckKeys(rig, node, key,
            {"name", "width", "height", "K", "distortion", "cam_from_lidar", "time_offset_ns",
             "images", "timestamps", "stamp_from_filename"});
  CameraModel model;
  model.name = String(rig, Require(rig, node, key, "name"), key + ".name");
  const double width = Number(rig, Require(rig, node, key, "width"), key + ".width");
  const double height = Number(rig, Require(rig, node, key, "height"), key + ".height");
  if (width < 1 || height < 1 || width > 100000 || height > 100000 || width != std::floor(width) ||
      height != std::floor(height)) {
    throw rig.Bad(key + ".width/height",
                  fmt::format("image size {}x{} must be positive integers", width, height));
  }
  model.width = static_cast<int>(width);
  model.height = static_cast<int>(height);
  const auto k =
      SizedNumbers(rig, Require(rig, node, key, "K"), key + ".K", {9}, "a 3x3 matrix (9 numbers)");
  model.K = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(k.data());
  if (!(model.K(0, 0) > 0.0) || !(model.K(1, 1) > 0.0) || model.K(1, 0) != 0.0 ||
      model.K(2, 0) != 0.0 || model.K(2, 1) != 0.0 || std::abs(model.K(2, 2) - 1.0) > 1e-9) {
    throw rig.Bad(key + ".K", "must be [fx, s, cx, 0, fy, cy, 0, 0, 1] with fx, fy > 0");
  }
  if (const YAML::Node d = node["distortion"]) {
    const std::string dkey = key + ".distortion";
    CheckKeys(rig, d, dkey, {"model", "coeffs"});
    const std::string name = String(rig, Require(rig, d, dkey, "model"), dkey + ".model");
    if (name == "radtan" || name == "plumb_bob" || name == "opencv") {
      model.distortion = SizedNumbers(rig, Require(rig, d, dkey, "coeffs"), dkey + ".coeffs",
                                      {4, 5}, "4 or 5 numbers [k1, k2, p1, p2(, k3)]");
    } else if (name != "none") {
      throw rig.Bad(dkey + ".model", fmt::format("'{}' is not supported (none, radtan)", name));
    }
  }
  model.cam_from_lidar =
      Transform(rig, Require(rig, node, key, "cam_from_lidar"), key + ".cam_from_lidar");
  if (node["time_offset_ns"])
    model.time_offset_ns = Integer(rig, node["time_offset_ns"], key + ".time_offset_ns");
  return model;
}

// A trajectory file: whitespace-separated columns, '#' comments, blank lines skipped.
std::vector<std::vector<double>> ReadColumns(const fs::path& path, std::size_t columns,
                                             std::vector<std::int64_t>& stamps) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), "cannot open trajectory file");
  std::vector<std::vector<double>> rows;
  std::size_t number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream fields(line);
    std::string first;
    if (!(fields >> first)) continue;
    const auto stamp = ParseNanoseconds(first);
    if (!stamp)
      throw InputError(path.string(),
                       fmt::format("line {}: '{}' is not a timestamp in ns", number, first));
    std::vector<double> row;
    for (std::string token; fields >> token && row.size() <= columns;) {
      char* end = nullptr;
      const double x = std::strtod(token.c_str(), &end);
      if (end != token.c_str() + token.size() || !std::isfinite(x)) {
        throw InputError(path.string(),
                         fmt::format("line {}: '{}' is not a number", number, token));
      }
      row.push_back(x);
    }
    if (row.size() != columns) {
      throw InputError(path.string(),
                       fmt::format("line {}: expected {} values after the timestamp, got {}",
                                   number, columns, row.size()));
    }
    if (!stamps.empty() && *stamp <= stamps.back()) {
      throw InputError(path.string(), fmt::format("line {}: timestamps must increase", number));
    }
    stamps.push_back(*stamp);
    rows.push_back(std::move(row));
  }
  if (rows.empty()) throw InputError(path.string(), "no trajectory samples");
  return rows;
}

void ReadTrajectory(const Rig& rig, const YAML::Node& node, const PoseOptions& poses,
                    std::int64_t first_scan_ns, Drive& drive) {
  const std::string key = "trajectory";
  CheckKeys(rig, node, key, {"format", "file", "angles", "origin"});
  const std::string format = String(rig, Require(rig, node, key, "format"), key + ".format");
  const fs::path file =
      DataPath(rig, String(rig, Require(rig, node, key, "file"), key + ".file"), key + ".file");
  drive.trajectory = Trajectory();
  drive.trajectory.set_limits(poses.limits());
  std::vector<std::int64_t> stamps;
  if (format == "poses") {
    const auto rows = ReadColumns(file, 7, stamps);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const auto& r = rows[i];
      const Eigen::Quaterniond q(r[6], r[3], r[4], r[5]);
      if (std::abs(q.norm() - 1.0) > 1e-3) {
        throw InputError(file.string(), fmt::format("sample {}: quaternion norm {:.6f} is not 1",
                                                    i + 1, q.norm()));
      }
      drive.trajectory.Add(stamps[i],
                           MakeIsometry(q.normalized().toRotationMatrix(), {r[0], r[1], r[2]}));
    }
    drive.map_frame = "rig";
    drive.map_frame_description =
        fmt::format("the frame of the poses in {}", file.filename().string());
    return;
  }
  if (format != "gnss")
    throw rig.Bad(key + ".format", fmt::format("'{}' must be poses or gnss", format));
  const std::string angles = node["angles"] ? String(rig, node["angles"], key + ".angles") : "rad";
  if (angles != "rad" && angles != "deg") throw rig.Bad(key + ".angles", "must be rad or deg");
  const double scale = angles == "deg" ? M_PI / 180.0 : 1.0;
  const auto rows = ReadColumns(file, 6, stamps);
  std::vector<InsFix> fixes;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    if (std::abs(r[0]) > 90.0 || std::abs(r[1]) > 180.0) {
      throw InputError(file.string(),
                       fmt::format("sample {}: latitude/longitude out of range", i + 1));
    }
    fixes.push_back({{r[0], r[1], r[2]}, r[3] * scale, r[4] * scale, r[5] * scale});
  }
  GeoPoint origin;
  if (poses.origin.size() == 3) {
    origin = {poses.origin[0], poses.origin[1], poses.origin[2]};
  } else if (node["origin"]) {
    const auto o =
        SizedNumbers(rig, node["origin"], key + ".origin", {3}, "[latitude, longitude, altitude]");
    origin = {o[0], o[1], o[2]};
  } else {
    // The first fix used: the last one at or before the first scan (else the first one).
    std::size_t i = 0;
    while (i + 1 < stamps.size() && stamps[i + 1] <= first_scan_ns) ++i;
    origin = fixes[i].position;
  }
  const PoseConvention convention = ParsePoseConvention(poses.convention);
  for (std::size_t i = 0; i < fixes.size(); ++i) {
    drive.trajectory.Add(stamps[i], MapFromInsFix(origin, fixes[i], convention));
  }
  drive.origin = origin;
  drive.map_frame = convention == PoseConvention::kEnu ? "enu" : "kitti_mercator";
  drive.map_frame_description = fmt::format(
      "tangent plane at lat {:.9f} lon {:.9f} alt {:.3f} (x east, "
      "y north, z up)",
      origin.latitude, origin.longitude, origin.altitude);
}

const std::set<std::string> kScanExtensions = {".pcd", ".ply", ".bin", ".xyz",
                                               ".txt", ".csv", ".pts", ".las"};
const std::set<std::string> kImageExtensions = {".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff"};

}  // namespace

std::string ExpandVariables(const std::string& text, const std::string& file,
                            const std::string& key) {
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t open = text.find("${", i);
    if (open == std::string::npos) {
      out += text.substr(i);
      break;
    }
    out += text.substr(i, open - i);
    const std::size_t close = text.find('}', open);
    if (close == std::string::npos)
      throw InputError(file, fmt::format("{}: unclosed '${{' in '{}'", key, text));
    const std::string inner = text.substr(open + 2, close - open - 2);
    const std::size_t dash = inner.find(":-");
    const std::string name = inner.substr(0, dash);
    const char* value = name.empty() ? nullptr : std::getenv(name.c_str());
    if (value && *value) {
      out += value;
    } else if (dash != std::string::npos) {
      out += inner.substr(dash + 2);
    } else {
      throw InputError(
          file, fmt::format("{}: environment variable {} is not set (use ${{{}:-default}})", key,
                            name, name));
    }
    i = close + 1;
  }
  return out;
}

Drive OpenRig(const fs::path& input, const DatasetOptions& dataset, const PoseOptions& poses) {
  const fs::path rig_file = fs::is_directory(input) ? input / "rig.yaml" : input;
  Rig rig{rig_file.string(), rig_file.parent_path()};
  YAML::Node root;
  try {
    root = YAML::Load(ReadFileToString(rig_file));
  } catch (const YAML::Exception& e) {
    throw InputError(rig.file, fmt::format("not valid YAML: {}", e.what()));
  }
  try {
    CheckKeys(rig, root, "",
              {"rig", "name", "data_root", "dataset", "lidar", "cameras", "trajectory"});
    if (!root["rig"] || Number(rig, root["rig"], "rig") != 1) {
      throw rig.Bad("rig", "required schema version 'rig: 1' is missing or unsupported");
    }
    if (root["data_root"])
      rig.base = DataPath(rig, String(rig, root["data_root"], "data_root"), "data_root");

    // A pointer to a dataset the dedicated readers understand.
    if (const YAML::Node d = root["dataset"]) {
      CheckKeys(rig, d, "dataset", {"kind", "path", "drive"});
      DatasetOptions delegated = dataset;
      delegated.kind = String(rig, Require(rig, d, "dataset", "kind"), "dataset.kind");
      if (delegated.kind != "kitti_raw" && delegated.kind != "kitti_odometry") {
        throw rig.Bad("dataset.kind", "must be kitti_raw or kitti_odometry");
      }
      if (d["drive"]) delegated.drive = String(rig, d["drive"], "dataset.drive");
      const fs::path path = DataPath(
          rig, String(rig, Require(rig, d, "dataset", "path"), "dataset.path"), "dataset.path");
      if (!fs::exists(path))
        throw rig.Bad("dataset.path", fmt::format("not found: {}", path.string()));
      for (const char* other : {"lidar", "cameras", "trajectory"}) {
        if (root[other]) throw rig.Bad(other, "not allowed together with 'dataset'");
      }
      Drive drive = OpenDrive(path, delegated, poses);
      drive.source = rig_file;
      if (root["name"]) drive.name = String(rig, root["name"], "name");
      return drive;
    }

    const FrameRange range = ParseFrameRange(dataset.frames, "dataset.frames");
    Drive drive;
    drive.kind = "rig";
    drive.source = rig_file;
    drive.root = rig.base;
    drive.name = root["name"] ? String(rig, root["name"], "name")
                              : rig_file.parent_path().filename().string();
    drive.body_frame = "body";

    // --- lidar ---
    const YAML::Node lidar = Require(rig, root, "", "lidar");
    CheckKeys(rig, lidar, "lidar",
              {"name", "format", "scans", "timestamps", "stamp_from_filename", "point_time",
               "rotation", "body_from_lidar", "ego_box"});
    if (lidar["name"]) drive.lidar.name = String(rig, lidar["name"], "lidar.name");
    if (lidar["format"]) {
      drive.lidar.read.format = String(rig, lidar["format"], "lidar.format");
      const std::set<std::string> formats = {"auto", "pcd", "ply", "bin", "xyz", "las"};
      if (!formats.count(drive.lidar.read.format))
        throw rig.Bad("lidar.format", "must be auto, pcd, ply, bin, xyz or las");
    }
    PointTimeSource declared = PointTimeSource::kNone;
    if (lidar["point_time"]) {
      const std::string t = String(rig, lidar["point_time"], "lidar.point_time");
      if (t == "none")
        declared = PointTimeSource::kNone;
      else if (t == "azimuth")
        declared = PointTimeSource::kAzimuth;
      else if (t == "field_relative")
        declared = PointTimeSource::kFileRelative;
      else if (t == "field_absolute")
        declared = PointTimeSource::kFileAbsolute;
      else
        throw rig.Bad("lidar.point_time",
                      "must be none, azimuth, field_relative or field_absolute");
    }
    drive.lidar.point_time = detail::ResolvePointTime(dataset.point_time, declared);
    drive.lidar.rotation =
        ParseLidarRotation(lidar["rotation"] ? String(rig, lidar["rotation"], "lidar.rotation")
                                             : dataset.lidar_rotation);
    if (lidar["body_from_lidar"])
      drive.body_from_lidar = Transform(rig, lidar["body_from_lidar"], "lidar.body_from_lidar");
    if (lidar["ego_box"]) {
      drive.lidar.ego_box = SizedNumbers(rig, lidar["ego_box"], "lidar.ego_box", {6},
                                         "[xmin, xmax, ymin, ymax, zmin, zmax]");
      const auto& b = drive.lidar.ego_box;
      if (b[0] > b[1] || b[2] > b[3] || b[4] > b[5])
        throw rig.Bad("lidar.ego_box", "each min must be <= its max");
    }
    const auto scans = ReadEntries(rig, lidar, "lidar", "scans", kScanExtensions);

    // --- cameras ---
    std::vector<std::pair<CameraModel, std::vector<Entry>>> cameras;
    if (const YAML::Node list = root["cameras"]) {
      if (!list.IsSequence()) throw rig.Bad("cameras", "expected a list of cameras");
      std::set<std::string> names;
      for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string key = fmt::format("cameras[{}]", i);
        CameraModel model = ReadCamera(rig, list[i], key);
        if (!names.insert(model.name).second)
          throw rig.Bad(key + ".name", fmt::format("duplicate camera '{}'", model.name));
        cameras.emplace_back(std::move(model),
                             ReadEntries(rig, list[i], key, "images", kImageExtensions));
      }
    }

    // --- trajectory ---
    const bool moving = static_cast<bool>(root["trajectory"]);
    const auto half_sweep = static_cast<std::int64_t>(std::llround(dataset.sweep_period * 0.5e9));
    const bool timed = drive.lidar.point_time != PointTimeSource::kNone;
    std::vector<ScanFrame> frames;
    for (std::size_t i = 0; i < scans.size(); ++i) {
      const int index = static_cast<int>(i);
      if (!range.Contains(index)) continue;
      if (!scans[i].stamp_ns && moving) {
        throw rig.Bad("lidar.scans",
                      fmt::format("{} has no timestamp (needed with a trajectory: give stamp_ns, "
                                  "timestamps or stamp_from_filename)",
                                  scans[i].path.string()));
      }
      ScanFrame frame;
      frame.index = index;
      frame.path = scans[i].path;
      frame.stamp_ns = scans[i].stamp_ns.value_or(0);
      frame.start_ns = frame.stamp_ns - (timed ? half_sweep : 0);
      frame.end_ns = frame.stamp_ns + (timed ? half_sweep : 0);
      frames.push_back(frame);
    }
    std::sort(frames.begin(), frames.end(), [](const ScanFrame& a, const ScanFrame& b) {
      return a.stamp_ns != b.stamp_ns ? a.stamp_ns < b.stamp_ns : a.index < b.index;
    });
    if (moving) {
      ReadTrajectory(rig, root["trajectory"], poses, frames.empty() ? 0 : frames.front().start_ns,
                     drive);
    } else {
      drive.trajectory = Trajectory::Static();
      drive.map_frame =
          drive.body_from_lidar.isApprox(Eigen::Isometry3d::Identity()) ? "lidar" : "body";
      drive.map_frame_description = "static rig: the " + drive.map_frame + " frame (identity pose)";
      if (frames.size() > 1) {
        LogWarn("{}: {} scans and no trajectory: all are treated as taken from one static pose",
                rig.file, frames.size());
      }
    }
    for (const auto& frame : frames) {
      if (detail::SweepHasPoses(drive.trajectory, frame, drive.lidar.name, drive.skipped))
        drive.scans.push_back(frame);
    }

    for (std::size_t c = 0; c < cameras.size(); ++c) {
      auto& [model, entries] = cameras[c];
      CameraStream camera;
      camera.model = model;
      for (std::size_t i = 0; i < entries.size(); ++i) {
        const int index = static_cast<int>(i);
        if (!range.Contains(index)) continue;
        if (!entries[i].stamp_ns && moving) {
          throw rig.Bad(fmt::format("cameras[{}].images", c),
                        fmt::format("{} has no timestamp (needed with a trajectory)",
                                    entries[i].path.string()));
        }
        camera.frames.push_back({index, entries[i].path, entries[i].stamp_ns.value_or(0)});
      }
      if (dataset.check_image_size) {
        detail::CheckImageSizes(camera, fmt::format("{} cameras[{}].width/height", rig.file, c));
      }
      detail::DropImagesWithoutPose(drive.trajectory, camera, drive.skipped);
      drive.cameras.push_back(std::move(camera));
    }
    return drive;
  } catch (const YAML::Exception& e) {
    throw InputError(rig.file, fmt::format("malformed YAML value: {}", e.what()));
  } catch (const fs::filesystem_error& e) {
    throw detail::UnreadablePath(rig.file, e);
  }
}

}  // namespace landmarker

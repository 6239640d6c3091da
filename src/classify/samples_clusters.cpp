// Corrected detector output: clusters.csv (a person fixed the class column) + clusters.pcd.
#include "samples_internal.h"

#include "landmarker/core/atomic_file.h"
#include "landmarker/core/error.h"
#include "landmarker/core/log.h"
#include "landmarker/io/cloud_io.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <sstream>

namespace landmarker {
namespace fs = std::filesystem;

namespace {

std::string Trim(std::string s) {
  auto blank = [](unsigned char c) { return std::isspace(c) || c == '"'; };
  while (!s.empty() && blank(static_cast<unsigned char>(s.back()))) s.pop_back();
  std::size_t b = 0;
  while (b < s.size() && blank(static_cast<unsigned char>(s[b]))) ++b;
  return s.substr(b);
}

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(Trim(cell));
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

}  // namespace

std::vector<LabelledObject> LoadClusterCsvSamples(const fs::path& csv) {
  const std::string text = ReadFileToString(csv);
  std::istringstream lines(text);
  std::string line;
  if (!std::getline(lines, line)) throw InputError(csv.string(), "empty file");
  const std::vector<std::string> header = SplitCsv(line);
  auto column = [&](std::initializer_list<const char*> names) -> int {
    for (std::size_t i = 0; i < header.size(); ++i) {
      for (const char* name : names) {
        if (Lower(header[i]) == name) return static_cast<int>(i);
      }
    }
    return -1;
  };
  const int id_column = column({"cluster_id", "id", "cluster"});
  const int class_column = column({"class", "class_name"});
  if (id_column < 0 || class_column < 0) {
    throw InputError(csv.string(), "needs a header with 'cluster_id' and 'class' columns");
  }

  std::map<long long, std::string> class_of;
  int row = 1, skipped = 0;
  while (std::getline(lines, line)) {
    ++row;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (Trim(line).empty() || line[0] == '#') continue;
    const std::vector<std::string> cells = SplitCsv(line);
    if (static_cast<int>(cells.size()) <= std::max(id_column, class_column)) {
      throw InputError(csv.string(), fmt::format("row {}: too few columns", row));
    }
    long long id = 0;
    try {
      std::size_t used = 0;
      id = std::stoll(cells[static_cast<std::size_t>(id_column)], &used);
      if (used != cells[static_cast<std::size_t>(id_column)].size()) throw std::invalid_argument("");
    } catch (const std::exception&) {
      throw InputError(csv.string(), fmt::format("row {}: cluster id '{}' is not an integer", row,
                                                 cells[static_cast<std::size_t>(id_column)]));
    }
    const std::string class_name = Lower(cells[static_cast<std::size_t>(class_column)]);
    if (class_name.empty() || class_name == "?" || class_name == kIgnoreClass || class_name == "skip") {
      ++skipped;
      continue;
    }
    if (!class_of.emplace(id, class_name).second) {
      throw InputError(csv.string(), fmt::format("row {}: cluster id {} appears twice", row, id));
    }
  }

  const fs::path pcd = csv.parent_path() / "clusters.pcd";
  if (!fs::is_regular_file(pcd)) throw InputError(pcd.string(), "not found (expected beside the csv)");
  const PointCloud clusters = ReadCloud(pcd);
  const ExtraChannel* ids = nullptr;
  for (const ExtraChannel& channel : clusters.extra) {
    if (channel.name == "cluster" || channel.name == "cluster_id") ids = &channel;
  }
  if (!ids) throw InputError(pcd.string(), "has no 'cluster' field");
  std::map<long long, std::vector<std::size_t>> members;
  for (std::size_t i = 0; i < ids->values.size(); ++i) {
    members[std::llround(ids->values[i])].push_back(i);
  }

  std::vector<LabelledObject> objects;
  for (const auto& [id, class_name] : class_of) {
    const auto it = members.find(id);
    if (it == members.end()) {
      LogWarn("{}: cluster {} has no points in {}", csv.string(), id, pcd.string());
      continue;
    }
    LabelledObject o;
    o.cloud.origin = clusters.origin;
    for (std::size_t i : it->second) o.cloud.points.push_back(clusters.points[i]);
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const auto& p : o.cloud.points) centroid += p.cast<double>();
    centroid = clusters.origin + centroid / static_cast<double>(o.cloud.points.size());
    o.class_name = class_name;
    o.group = CellGroup(csv.string(), centroid.x(), centroid.y(), 10.0);
    o.source = fmt::format("{}#{}", csv.string(), id);
    objects.push_back(std::move(o));
  }
  LogInfo("{}: {} corrected clusters ({} rows skipped)", csv.string(), objects.size(), skipped);
  return objects;
}

}  // namespace landmarker

#include "landmarker/classify/training_samples.h"

#include "samples_internal.h"

#include "landmarker/core/cancel.h"
#include "landmarker/core/error.h"
#include "landmarker/core/log.h"
#include "landmarker/core/progress.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace landmarker {
namespace fs = std::filesystem;

namespace {

// SemanticKITTI semantic ids of the classes we learn.
constexpr std::uint32_t kPole = 80, kTrafficSign = 81, kTrunk = 71, kVegetation = 70;

}  // namespace

SampleSpec ParseSampleSpec(const std::string& text) {
  static const std::map<std::string, std::string> kinds = {
      {"scans", "scans"},   {"semantickitti", "scans"}, {"sim", "scans"},
      {"instances", "instances"}, {"dales", "dales"},  {"objects", "objects"},
      {"clusters", "clusters"}, {"map", "map"}};
  const auto colon = text.find(':');
  const std::string kind = colon == std::string::npos ? "" : text.substr(0, colon);
  const auto it = kinds.find(kind);
  if (it == kinds.end() || colon + 1 >= text.size()) {
    throw UsageError(fmt::format(
        "--samples '{}': expected KIND:PATH with KIND one of scans (alias semantickitti, sim), "
        "instances, dales, objects, clusters, map",
        text));
  }
  SampleSpec spec{it->second, text.substr(colon + 1), text, 0};
  const std::string path = spec.path.string();
  const auto at = path.rfind('@');
  if ((spec.kind == "scans" || spec.kind == "instances") && at != std::string::npos &&
      at + 1 < path.size() && path.find('/', at) == std::string::npos) {
    const std::string step = path.substr(at + 1);
    if (step.find_first_not_of("0123456789") != std::string::npos || std::stoll(step) < 1 ||
        std::stoll(step) > 1000000) {
      throw UsageError(fmt::format("--samples '{}': '@{}' must be a scan step >= 1", text, step));
    }
    spec.scan_step = static_cast<int>(std::stoll(step));
    spec.path = path.substr(0, at);
  }
  return spec;
}

std::vector<LabelledObject> LoadSamples(const SampleSpec& spec, const SampleOptions& options,
                                        const ScanClusterSource& scan_source) {
  std::error_code ec;
  if (!fs::exists(spec.path, ec)) throw InputError(spec.path.string(), "not found");
  std::vector<LabelledObject> objects;
  if (spec.kind == "dales") {
    objects = LoadDalesSamples(spec.path);
  } else if (spec.kind == "objects") {
    objects = LoadObjectFolderSamples(spec.path);
  } else if (spec.kind == "scans" || spec.kind == "instances") {
    SampleOptions scan_options = options;
    if (spec.scan_step > 0) scan_options.scan_step = spec.scan_step;
    objects = LoadScanSamples(spec.path, scan_options, scan_source, spec.kind == "instances");
  } else if (spec.kind == "map") {
    objects = LoadMapSamples(spec.path, options, scan_source);
  } else if (spec.kind == "clusters") {
    objects = LoadClusterCsvSamples(fs::is_directory(spec.path, ec) ? spec.path / "clusters.csv"
                                                                    : spec.path);
  } else {
    throw UsageError(fmt::format("--samples '{}': unknown kind '{}'", spec.text, spec.kind));
  }
  if (objects.empty()) throw InputError(spec.path.string(), "no labelled objects found");
  return objects;
}

std::string DalesClass(int index) {
  switch (index / 100) {
    case 0:
    case 1:
    case 2:
      return index >= 0 ? "none" : "";
    case 3:
      return "pole";
    case 4:
      return "tree";
    default:
      return "";
  }
}

std::string ClassFromSemanticLabels(const std::vector<std::uint32_t>& labels,
                                    const SampleOptions& options) {
  if (labels.empty()) return "";
  std::size_t pole = 0, trunk = 0, crown = 0;
  for (std::uint32_t word : labels) {
    const std::uint32_t semantic = word & 0xFFFFu;
    if (semantic == kPole || semantic == kTrafficSign) ++pole;
    if (semantic == kTrunk) ++trunk;
    if (semantic == kVegetation) ++crown;
  }
  const double n = static_cast<double>(labels.size());
  // A crown counts towards a tree only when the cluster holds its trunk.
  const std::size_t tree =
      trunk >= static_cast<std::size_t>(std::max(options.min_trunk_points, 1)) ? trunk + crown : 0;
  const std::size_t none = labels.size() - pole - tree;
  const std::size_t best = std::max({pole, tree, none});
  if (static_cast<double>(best) < options.min_purity * n) return "";
  if (best == pole) return "pole";
  if (best == tree) return "tree";
  return "none";
}

std::string CellGroup(const std::string& prefix, double x, double y, double cell) {
  return fmt::format("{}:{}:{}", prefix, static_cast<long long>(std::floor(x / cell)),
                     static_cast<long long>(std::floor(y / cell)));
}

std::vector<fs::path> CloudFilesIn(const fs::path& dir) {
  static const std::set<std::string> extensions = {".pcd", ".ply", ".xyz", ".txt", ".pts",
                                                   ".asc", ".csv", ".bin", ".las"};
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (!entry.is_regular_file()) continue;
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (extensions.count(ext)) files.push_back(entry.path());
  }
  if (ec) throw InputError(dir.string(), "cannot list folder: " + ec.message());
  std::sort(files.begin(), files.end());
  return files;
}

TrainingSet BuildTrainingSet(const std::vector<LabelledObject>& objects,
                             const FeatureOptions& feature_options) {
  TrainingSet set;
  std::set<std::string> names;
  for (const auto& o : objects) names.insert(o.class_name);
  for (const char* standard : {"none", "pole", "tree"}) {
    if (names.erase(standard)) set.class_names.emplace_back(standard);
  }
  set.class_names.insert(set.class_names.end(), names.begin(), names.end());

  const long long n = static_cast<long long>(objects.size());
  set.features.resize(objects.size());
  Progress progress("features", objects.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (long long i = 0; i < n; ++i) {
    if (CancelRequested()) continue;
    set.features[static_cast<std::size_t>(i)] =
        ComputeObjectFeatures(objects[static_cast<std::size_t>(i)].cloud, feature_options);
    progress.Add();
  }
  progress.Finish();
  ThrowIfCancelled();
  for (const auto& o : objects) {
    const auto it = std::find(set.class_names.begin(), set.class_names.end(), o.class_name);
    set.labels.push_back(static_cast<int>(it - set.class_names.begin()));
    set.groups.push_back(o.group);
  }
  return set;
}

}  // namespace landmarker

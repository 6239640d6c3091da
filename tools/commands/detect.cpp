// landmarker detect: 3-D landmarks (poles, trees, ...) on a point-cloud map.
#include "cli.h"

#include "landmarker/classify/forest.h"
#include "landmarker/core/error.h"
#include "landmarker/core/log.h"
#include "landmarker/io/cloud_io.h"
#include "landmarker/pipeline/detect.h"
#include "landmarker/pipeline/detect_outputs.h"
#include "landmarker/pipeline/run.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <map>
#include <optional>

namespace landmarker::cli {
namespace {

namespace fs = std::filesystem;

int RunDetect(Invocation& invocation) {
  const fs::path map_path = invocation.Require("--map");
  const fs::path out_dir = invocation.Require("--output");
  Config& config = invocation.config();
  if (auto method = invocation.Get("--method")) {
    if (*method != "rules" && *method != "forest") {
      throw UsageError(fmt::format("--method must be rules or forest, got '{}'", *method));
    }
    config.detect.method = *method;
  }
  if (auto model = invocation.Get("--model")) config.detect.model = *model;
  DetectionOptions options = DetectionOptionsFromConfig(config);
  if (const auto problems = options.Check(); !problems.empty()) {
    throw ConfigError(fmt::format("invalid configuration: {}", fmt::join(problems, "; ")));
  }

  // The model first: a wrong model file should fail before minutes of segmentation.
  std::optional<ForestModel> model;
  if (config.detect.method == "forest") {
    const fs::path model_path = config.detect.model.empty() ? DefaultForestModelPath()
                                                            : fs::path(config.detect.model);
    if (!fs::exists(model_path)) {
      throw InputError(model_path.string(),
                       "model file not found (give one with --model, train one with 'landmarker "
                       "train', or use --method rules)");
    }
    model = LoadForestModel(model_path);
    LogInfo("model {}: classes {}", model_path.string(), fmt::join(model->class_names(), ", "));
  }

  const CloudReadResult read = ReadCloudFile(map_path, config.io);
  if (read.invalid_points > 0) {
    LogWarn("{}: {} NaN/Inf points ignored", map_path.string(), read.invalid_points);
  }
  if (read.cloud.empty()) throw InputError(map_path.string(), "the map has no (valid) points");
  const std::optional<GeoPoint> origin = ReadMapOrigin(map_path);
  LogInfo("map {}: {} points{}", map_path.string(), read.cloud.size(),
          origin ? fmt::format(", georeferenced at {:.7f} {:.7f}", origin->latitude, origin->longitude)
                 : std::string(", not georeferenced"));

  const DetectionResult result =
      DetectLandmarks(read.cloud, options, model ? &*model : nullptr);
  if (result.segmentation.clusters.empty()) LogWarn("no clusters found: the outputs are empty");
  if (std::error_code ec; !fs::create_directories(out_dir, ec) && ec) {
    throw IoError(out_dir.string(), "cannot create folder: " + ec.message());
  }
  WriteDetectionOutputs(out_dir, read.cloud, result, origin);
  WriteEffectiveConfig(config, out_dir);

  std::map<std::string, int> counts;
  for (const auto& l : result.landmarks.landmarks) ++counts[l.class_name];
  nlohmann::ordered_json summary = {{"output", out_dir.string()},
                                    {"method", result.method},
                                    {"points", read.cloud.size()},
                                    {"clusters", result.segmentation.clusters.size()},
                                    {"landmarks", result.landmarks.landmarks.size()},
                                    {"per_class", counts},
                                    {"georeferenced", origin.has_value()},
                                    {"seconds", result.seconds_total}};
  LogInfo("{} landmarks from {} clusters in {:.2f} s -> {}", result.landmarks.landmarks.size(),
          result.segmentation.clusters.size(), result.seconds_total, out_dir.string());
  std::fputs((summary.dump() + "\n").c_str(), stdout);
  return 0;
}

const bool kRegistered = Register({
    .name = "detect",
    .summary = "detect 3-D landmarks (poles, trees) on a point-cloud map",
    .description =
        "Outlier removal, Difference of Normals, Euclidean clustering and stitching of vertical\n"
        "fragments, then per cluster either the pole rules (--method rules) or a loose geometric\n"
        "filter and the random forest (--method forest, the default; classes from the model).\n"
        "Writes into DIR: landmarks.json, landmarks.geojson (when MAP has a <name>.json or\n"
        "map.json with a geodetic origin beside it, as build-map writes), candidates.json (every\n"
        "candidate with its class, none included, id = cluster id; 'label --landmarks' draws it\n"
        "for review), clusters.pcd (x y z, cluster, class = index into the landmark classes or\n"
        "-1), clusters.csv (one row per cluster; correct its class column and pass it to\n"
        "'train --samples clusters:FILE') and config.yaml. Prints a JSON summary on stdout.\n"
        "Tune with the outliers, don, clustering, columns, stitching, shafts, stems, geometry,\n"
        "rules and detect sections (see print-config).",
    .options = {{"--map", "MAP", "the map (.pcd .ply .bin .xyz .las) (required)"},
                {"--output", "DIR", "output folder (required)"},
                {"--method", "rules|forest", "detector (default: detect.method = forest)"},
                {"--model", "FILE", "forest model (default: the shipped config/models model)"}},
    .run = RunDetect,
});

}  // namespace
}  // namespace landmarker::cli

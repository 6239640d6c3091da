// landmarker classify: class and per-class scores of clouds that are one object each.
#include "cli.h"

#include "landmarker/classify/forest.h"
#include "landmarker/core/error.h"
#include "landmarker/core/log.h"
#include "landmarker/io/cloud_io.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cstdio>

namespace landmarker::cli {
namespace {

int RunClassify(Invocation& invocation) {
  const std::filesystem::path model_path =
      invocation.Get("--model").value_or(DefaultForestModelPath().string());
  const ForestModel model = LoadForestModel(model_path);
  LogInfo("model {}: classes {}, layout {}", model_path.string(), fmt::join(model.class_names(), ", "),
          model.feature_layout());

  std::vector<PointCloud> objects;
  for (const std::string& file : invocation.positional()) {
    objects.push_back(ReadCloud(file, invocation.config().io));
    if (objects.back().empty()) LogWarn("{}: no points", file);
  }
  const std::vector<ClassScores> scores = ClassifyObjects(model, objects);
  const auto& names = model.class_names();
  const auto& files = invocation.positional();

  if (invocation.Has("--json")) {
    nlohmann::ordered_json out;
    out["model"] = model_path.string();
    out["classes"] = names;
    out["results"] = nlohmann::json::array();
    for (std::size_t i = 0; i < files.size(); ++i) {
      nlohmann::ordered_json r;
      r["file"] = files[i];
      r["class"] = scores[i].class_name;
      r["score"] = scores[i].score;
      nlohmann::ordered_json per_class;
      for (std::size_t c = 0; c < names.size(); ++c) per_class[names[c]] = scores[i].per_class[c];
      r["scores"] = per_class;
      r["num_points"] = objects[i].size();
      out["results"].push_back(r);
    }
    std::printf("%s\n", out.dump(2).c_str());
    return 0;
  }
  std::size_t width = 4;
  for (const auto& f : files) width = std::max(width, f.size());
  std::string header = fmt::format("{:<{}}  {:<8} {:>6}", "file", width, "class", "score");
  for (const auto& name : names) header += fmt::format(" {:>8}", name);
  std::printf("%s %8s\n", header.c_str(), "points");
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::string line = fmt::format("{:<{}}  {:<8} {:>6.3f}", files[i], width, scores[i].class_name,
                                   scores[i].score);
    for (double v : scores[i].per_class) line += fmt::format(" {:>8.3f}", v);
    std::printf("%s %8zu\n", line.c_str(), objects[i].size());
  }
  return 0;
}

const bool kRegistered = Register({
    .name = "classify",
    .summary = "class and per-class scores of clouds that are one object each",
    .description =
        "Describes every FILE (any readable cloud format, one object per file) with the model's "
        "features and prints the winning class, its score (the share of the forest's votes) and "
        "every class's score, as a table or as JSON. Without --model the shipped model is used "
        "(config/models/default.yml.gz, or $LANDMARKER_MODEL). Objects with fewer than 3 "
        "distinct points get class none with score 1.",
    .options = {{"--model", "FILE", "forest model (default: the shipped model)"},
                {"--json", "", "print JSON instead of a table"}},
    .positional = "FILE...",
    .min_positional = 1,
    .max_positional = 1000000,
    .run = RunClassify,
});

}  // namespace
}  // namespace landmarker::cli

// landmarker train: labelled samples -> features -> random forest model (optionally
// cross-validated first).
#include "cli.h"

#include "landmarker/classify/cross_validation.h"
#include "landmarker/classify/forest.h"
#include "landmarker/classify/training_samples.h"
#include "landmarker/core/error.h"
#include "landmarker/core/log.h"
#include "landmarker/pipeline/run.h"

#include <fmt/format.h>

#include <cstdio>
#include <map>

namespace landmarker::cli {
namespace {

int RunTrain(Invocation& invocation) {
  const std::filesystem::path output = invocation.Require("--output");
  const std::vector<std::string> spec_texts = invocation.All("--samples");
  if (spec_texts.empty()) throw UsageError("missing --samples KIND:PATH (at least one)");
  std::vector<SampleSpec> specs;
  for (const std::string& text : spec_texts) specs.push_back(ParseSampleSpec(text));
  const long long folds = invocation.GetInt("--cv", 0);
  if (folds == 1 || folds < 0) throw UsageError("--cv needs K >= 2 (or 0 for none)");

  Config& config = invocation.config();
  if (const auto problems = config.Check(); !problems.empty()) {
    throw ConfigError(fmt::format("{}", fmt::join(problems, "; ")));
  }
  ScanClusterSource scan_source;
  scan_source.segmentation = DetectionOptionsFromConfig(config).segmentation;  // as detect
  scan_source.ground_truth = config.ground_truth;
  scan_source.min_height = config.detect.filter_min_height;
  scan_source.max_xy_extent = config.detect.filter_max_xy_extent;
  scan_source.max_base_gap = config.detect.filter_max_base_gap;
  scan_source.max_hidden_base_gap = config.detect.filter_max_hidden_base_gap;

  std::vector<SampleSpec> test_specs;
  for (const std::string& text : invocation.All("--test")) test_specs.push_back(ParseSampleSpec(text));
  // Sample positions per source, for the per-source figures.
  std::vector<std::vector<std::size_t>> samples_of_spec;
  auto load = [&](const std::vector<SampleSpec>& which, const char* title, bool thin) {
    std::vector<LabelledObject> objects;
    samples_of_spec.clear();
    std::printf("%s:\n", title);
    for (const SampleSpec& spec : which) {
      std::vector<LabelledObject> loaded = LoadSamples(spec, config.training, scan_source);
      std::map<std::string, int> count;
      for (const auto& o : loaded) ++count[o.class_name];
      std::string summary;
      for (const auto& [name, n] : count) summary += fmt::format(" {} {}", name, n);
      std::printf("  %s: %zu objects (%s )\n", spec.text.c_str(), loaded.size(), summary.c_str());
      std::fflush(stdout);
      samples_of_spec.emplace_back();
      for (auto& o : loaded) {
        samples_of_spec.back().push_back(objects.size());
        objects.push_back(std::move(o));
      }
    }
    if (thin && config.training.thinned_copies > 0) {
      std::vector<LabelledObject> copies =
          ThinnedCopies(objects, config.training, static_cast<std::uint64_t>(config.forest.seed));
      std::printf("  thinned copies (training.thinned_copies %d): %zu objects\n",
                  config.training.thinned_copies, copies.size());
      for (auto& o : copies) objects.push_back(std::move(o));
    }
    return BuildTrainingSet(objects, config.features);
  };
  const TrainingSet set = load(specs, "samples", true);
  if (set.class_names.size() < 2) {
    throw InputError(spec_texts.front(), fmt::format("all samples are of class '{}': need at least "
                                                     "two classes",
                                                     set.class_names.front()));
  }

  TrainingInfo info;
  info.sources = spec_texts;
  if (folds >= 2) {
    const CrossValidationResult cv =
        CrossValidate(set, config.features, config.forest, static_cast<int>(folds));
    std::printf("%s", FormatCrossValidation(cv).c_str());
    if (specs.size() > 1) {
      for (std::size_t k = 0; k < specs.size(); ++k) {
        std::printf("-- of which %s:\n%s", specs[k].text.c_str(),
                    FormatCrossValidation(RestrictTo(cv, set, samples_of_spec[k])).c_str());
      }
    }
    info.cv_folds = cv.folds;
    info.cv_accuracy = cv.accuracy;
    info.cv_f1 = cv.f1;
  }
  ForestModel model = TrainForest(set, config.features, config.forest);
  info.created_by = model.training_info().created_by;
  info.samples_per_class = model.training_info().samples_per_class;
  info.config_yaml = ConfigToYaml(config, /*comments=*/false);
  model.training_info() = info;
  SaveForestModel(model, output);

  if (!test_specs.empty()) {
    const TrainingSet test = load(test_specs, "test samples", false);
    std::printf("%s", FormatCrossValidation(EvaluateForest(model, test)).c_str());
  }

  std::string classes;
  for (std::size_t c = 0; c < set.class_names.size(); ++c) {
    classes += fmt::format(" {} {}", set.class_names[c], info.samples_per_class[c]);
  }
  std::printf("model: %s (%zu samples:%s; %d trees, depth %d; %ju bytes)\n", output.string().c_str(),
              set.labels.size(), classes.c_str(), config.forest.trees, config.forest.max_depth,
              static_cast<std::uintmax_t>(std::filesystem::file_size(output)));
  return 0;
}

const bool kRegistered = Register({
    .name = "train",
    .summary = "train the landmark classifier (random forest) from labelled samples",
    .description =
        "Each --samples KIND:PATH adds labelled objects:\n"
        "  scans:DIR      labelled scans, SemanticKITTI (DIR/velodyne + DIR/labels) or a simulated\n"
        "                 drive (velodyne_points/{data,labels}); objects = the clusters of the\n"
        "                 detection front end that pass detect's candidate filter, labelled by the\n"
        "                 majority of their points (80/81 pole, 71 trunk + 70 crown tree, else\n"
        "                 none). Aliases semantickitti:DIR, sim:DIR.\n"
        "  instances:DIR  the same scans, poles and trees cut out by their labels (no none)\n"
        "  dales:DIR      DALES objects by file index (0-299 none, 300-399 pole, 400-499 tree)\n"
        "  objects:DIR    DIR/<class>/<file>: any class name, e.g. to add a class\n"
        "  clusters:FILE  a detect clusters.csv with a corrected class column (+ clusters.pcd)\n"
        "  map:FILE       a map or scan with FILE's folder/ground_truth/landmarks.json (a\n"
        "                 simulated drive after build-map --output SIMDIR/map.pcd, or a real\n"
        "                 scan labelled by hand): detect's candidates on it, labelled as eval\n"
        "                 matches them (else none; a truth of class ignore drops its candidate)\n"
        "The model stores its class names, the feature layout and settings, the training sources\n"
        "and the cross-validation figures. --cv K first reports a K-fold cross-validation\n"
        "(folds never split one object seen in several scans); --test scores the trained model on\n"
        "held-out samples (e.g. train on simulated drives, test on real scans). Settings: the\n"
        "features, forest and training sections of the configuration (and the front end's and\n"
        "detect's candidate filter for scans: and map:).",
    .options = {{"--output", "FILE", "model file to write (.yml, or .yml.gz compressed)"},
                {"--samples", "KIND:PATH", "labelled samples (see above)", true},
                {"--cv", "K", "K-fold cross-validation before training (K >= 2)"},
                {"--test", "KIND:PATH", "held-out samples to score the trained model on", true}},
    .run = RunTrain,
});

}  // namespace
}  // namespace landmarker::cli

// bench_feature_swap: which features make a model miss one class on another source. For every
// --test sample of --class that the model gives another class, each feature group in turn (the
// ESF, each eigenvalue and shape feature, each profile: names without their _N suffix) is
// replaced by the median of the --reference samples of that class, and the class's vote is read
// again. A group whose swap turns many misses into hits is where the test source differs from
// the reference in a way the forest relies on (e.g. real scans against simulated ones).
//   build/bench_feature_swap --model M.yml.gz --class pole
//       --reference sim:build/default_model_drives/sim2@4 --test scans:../shared/data/semantickitti_seq07
// Sources are the KIND:PATH specs of `landmarker train` (repeatable), loaded with the default
// settings. Plain main(); run on demand, never in CI.
#include "landmarker/classify/forest.h"
#include "landmarker/classify/training_samples.h"
#include "landmarker/core/error.h"
#include "landmarker/core/log.h"
#include "landmarker/features/object_features.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <exception>
#include <map>
#include <string>
#include <vector>

using namespace landmarker;

namespace {

TrainingSet LoadSet(const std::vector<std::string>& specs, const FeatureOptions& features) {
  std::vector<LabelledObject> objects;
  for (const std::string& text : specs) {
    std::vector<LabelledObject> loaded = LoadSamples(ParseSampleSpec(text), SampleOptions{}, {});
    for (auto& o : loaded) objects.push_back(std::move(o));
  }
  return BuildTrainingSet(objects, features);
}

int IndexOf(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

// Per-feature median over the samples of one label.
std::vector<float> Medians(const TrainingSet& set, int label) {
  std::vector<float> medians(FeatureCount(), 0.0f);
  for (std::size_t f = 0; f < medians.size(); ++f) {
    std::vector<float> values;
    for (std::size_t i = 0; i < set.features.size(); ++i) {
      if (set.labels[i] == label) values.push_back(set.features[i][f]);
    }
    if (values.empty()) continue;
    const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), mid, values.end());
    medians[f] = *mid;
  }
  return medians;
}

// Feature groups: a name without its trailing _<digits> ("esf_017" -> "esf").
std::vector<std::pair<std::string, std::vector<std::size_t>>> Groups() {
  std::vector<std::pair<std::string, std::vector<std::size_t>>> groups;
  const std::vector<std::string>& names = FeatureNames();
  for (std::size_t f = 0; f < names.size(); ++f) {
    std::string group = names[f];
    const std::size_t cut = group.find_last_of('_');
    if (cut != std::string::npos && cut + 1 < group.size() &&
        std::all_of(group.begin() + static_cast<std::ptrdiff_t>(cut) + 1, group.end(),
                    [](unsigned char c) { return std::isdigit(c) != 0; })) {
      group.resize(cut);
    }
    if (groups.empty() || groups.back().first != group) groups.push_back({group, {}});
    groups.back().second.push_back(f);
  }
  std::vector<std::size_t> not_esf;
  for (const auto& [name, members] : groups) {
    if (name != "esf") not_esf.insert(not_esf.end(), members.begin(), members.end());
  }
  groups.push_back({"(all but esf)", not_esf});
  return groups;
}

}  // namespace

int main(int argc, char** argv) {
  std::string model_path, class_name = "pole";
  std::vector<std::string> reference, test;
  for (int a = 1; a + 1 < argc; a += 2) {
    const std::string key = argv[a], value = argv[a + 1];
    if (key == "--model") model_path = value;
    else if (key == "--class") class_name = value;
    else if (key == "--reference") reference.push_back(value);
    else if (key == "--test") test.push_back(value);
    else {
      std::fprintf(stderr, "bench_feature_swap: unknown option %s\n", key.c_str());
      return 2;
    }
  }
  if (model_path.empty() || reference.empty() || test.empty()) {
    std::fprintf(stderr,
                 "usage: bench_feature_swap --model M --class C --reference KIND:PATH... "
                 "--test KIND:PATH...\n");
    return 2;
  }
  SetLogLevel(LogLevel::kWarn);
  try {
    const ForestModel model = LoadForestModel(model_path);
    const int vote = IndexOf(model.class_names(), class_name);
    if (vote < 0) throw InputError(model_path, "the model has no class " + class_name);
    const TrainingSet ref = LoadSet(reference, model.feature_options());
    const TrainingSet probe = LoadSet(test, model.feature_options());
    const int ref_label = IndexOf(ref.class_names, class_name);
    const int test_label = IndexOf(probe.class_names, class_name);
    if (ref_label < 0 || test_label < 0) {
      throw InputError("samples", "no " + class_name + " samples in the reference or test sources");
    }
    const std::vector<float> ref_median = Medians(ref, ref_label);
    const auto groups = Groups();
    std::map<std::string, double> gain;
    std::map<std::string, int> flips;
    int total = 0, missed = 0;
    for (std::size_t i = 0; i < probe.features.size(); ++i) {
      if (probe.labels[i] != test_label) continue;
      ++total;
      const ClassScores base = ClassifyFeatures(model, probe.features[i]);
      if (base.class_name == class_name) continue;
      ++missed;
      std::printf("missed sample %zu: %s, %s vote %.2f; swaps raising it > 0.1:", i,
                  base.class_name.c_str(), class_name.c_str(), base.per_class[vote]);
      for (const auto& [name, members] : groups) {
        std::vector<float> swapped = probe.features[i];
        for (std::size_t f : members) swapped[f] = ref_median[f];
        const ClassScores s = ClassifyFeatures(model, swapped);
        const double delta = s.per_class[vote] - base.per_class[vote];
        gain[name] += delta;
        if (s.class_name == class_name) ++flips[name];
        if (delta > 0.1) std::printf(" %s %.2f", name.c_str(), s.per_class[vote]);
      }
      std::printf("\n");
    }
    std::printf("\n%d %s samples in the test sources, %d missed\n", total, class_name.c_str(), missed);
    std::printf("%-22s %10s %8s\n", "group swapped", "mean gain", "flips");
    for (const auto& [name, members] : groups) {
      std::printf("%-22s %10.3f %8d\n", name.c_str(), missed ? gain[name] / missed : 0.0, flips[name]);
    }
    const std::vector<float> test_median = Medians(probe, test_label);
    std::printf("\n%-22s %12s %12s\n", "feature (median)", "reference", "test");
    for (std::size_t f = 0; f < FeatureCount(); ++f) {
      if (FeatureNames()[f].rfind("esf_", 0) == 0 && FeatureNames()[f] != "esf_valid") continue;
      std::printf("%-22s %12.4f %12.4f\n", FeatureNames()[f].c_str(), ref_median[f], test_median[f]);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_feature_swap: %s\n", e.what());
    return 1;
  }
  return 0;
}

#include "landmarker/classify/cross_validation.h"
#include "landmarker/classify/forest.h"
#include "landmarker/classify/training_samples.h"
#include "landmarker/core/atomic_file.h"
#include "landmarker/core/error.h"

#include "../features/synthetic_shapes.h"
#include "test_support.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>

namespace landmarker {
namespace {

using ::testing::HasSubstr;

// Fewer ESF triplets keep the suite fast; the classes stay separable.
FeatureOptions FastFeatures() {
  FeatureOptions f;
  f.esf_samples = 4000;
  return f;
}

ForestOptions SmallForest() {
  ForestOptions o;
  o.trees = 30;
  o.max_depth = 12;
  return o;
}

// Poles (thin cylinders), trees (trunk + crown), walls (planes) and optionally cars (boxes),
// with random sizes so that the classes overlap in no single trivial feature.
std::vector<LabelledObject> SyntheticObjects(int per_class, bool with_cars, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<LabelledObject> objects;
  auto add = [&](PointCloud cloud, const std::string& name) {
    LabelledObject o;
    o.cloud = std::move(cloud);
    o.class_name = name;
    o.group = name + std::to_string(objects.size());
    objects.push_back(std::move(o));
  };
  for (int i = 0; i < per_class; ++i) {
    const std::uint64_t s = rng();
    add(test::Cylinder(0.05 + 0.15 * u(rng), 2.0 + 6.0 * u(rng), 150 + int(600 * u(rng)), s, 0.01), "pole");
    add(test::Tree(1.0 + 2.0 * u(rng), 1.0 + 2.0 * u(rng), 300 + int(1200 * u(rng)), s), "tree");
    add(test::Plane(1.0 + 5.0 * u(rng), 1.0 + 3.0 * u(rng), 200 + int(800 * u(rng)), s, 0.02), "none");
    if (with_cars) {
      add(test::BoxSurface({3.5 + u(rng), 1.6 + 0.3 * u(rng), 1.4 + 0.2 * u(rng)}, 300 + int(900 * u(rng)), s),
          "car");
    }
  }
  return objects;
}

class SyntheticForest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    objects_ = new std::vector<LabelledObject>(SyntheticObjects(25, false, 42));
    set_ = new TrainingSet(BuildTrainingSet(*objects_, FastFeatures()));
  }
  static void TearDownTestSuite() {
    delete set_;
    delete objects_;
  }
  static std::vector<LabelledObject>* objects_;
  static TrainingSet* set_;
};
std::vector<LabelledObject>* SyntheticForest::objects_ = nullptr;
TrainingSet* SyntheticForest::set_ = nullptr;

TEST_F(SyntheticForest, ClassOrderIsNonePoleTree) {
  EXPECT_EQ(set_->class_names, (std::vector<std::string>{"none", "pole", "tree"}));
  EXPECT_EQ(set_->features.size(), 75u);
  EXPECT_EQ(set_->features[0].size(), FeatureCount());
}

TEST_F(SyntheticForest, CrossValidatedAccuracyIsHighOnSeparableShapes) {
  const CrossValidationResult cv = CrossValidate(*set_, FastFeatures(), SmallForest(), 5);
  std::printf("%s", FormatCrossValidation(cv).c_str());
  EXPECT_GE(cv.accuracy, 0.9);
  for (double f1 : cv.f1) EXPECT_GE(f1, 0.85);
  int total = 0;
  for (const auto& row : cv.confusion)
    for (int v : row) total += v;
  EXPECT_EQ(total, 75);
}

TEST_F(SyntheticForest, TrainingIsDeterministicAndSeedMatters) {
  const ForestModel a = TrainForest(*set_, FastFeatures(), SmallForest());
  const ForestModel b = TrainForest(*set_, FastFeatures(), SmallForest());
  ForestOptions other = SmallForest();
  other.seed = 99;
  const ForestModel c = TrainForest(*set_, FastFeatures(), other);
  const auto dir = test::ScratchDir();
  SaveForestModel(a, dir / "a.yml");
  SaveForestModel(b, dir / "b.yml");
  SaveForestModel(c, dir / "c.yml");
  EXPECT_EQ(ReadFileToString(dir / "a.yml"), ReadFileToString(dir / "b.yml"));
  EXPECT_NE(ReadFileToString(dir / "a.yml"), ReadFileToString(dir / "c.yml"));
}

TEST_F(SyntheticForest, SaveLoadRoundTripKeepsEverything) {
  ForestModel model = TrainForest(*set_, FastFeatures(), SmallForest());
  model.training_info().sources = {"synthetic:shapes"};
  model.training_info().cv_folds = 5;
  model.training_info().cv_accuracy = 0.96;
  model.training_info().config_yaml = "forest:\n  trees: 30\n";
  const auto dir = test::ScratchDir();
  for (const char* name : {"model.yml", "model.yml.gz"}) {
    SaveForestModel(model, dir / name);
    const ForestModel loaded = LoadForestModel(dir / name);
    EXPECT_EQ(loaded.class_names(), model.class_names());
    EXPECT_EQ(loaded.feature_layout(), FeatureLayout());
    EXPECT_EQ(loaded.feature_options().esf_samples, 4000);
    EXPECT_EQ(loaded.feature_options().esf_seed, 1);
    EXPECT_EQ(loaded.forest_options().trees, 30);
    EXPECT_EQ(loaded.forest_options().max_depth, 12);
    EXPECT_EQ(loaded.training_info().samples_per_class, (std::vector<int>{25, 25, 25}));
    EXPECT_EQ(loaded.training_info().sources, (std::vector<std::string>{"synthetic:shapes"}));
    EXPECT_DOUBLE_EQ(loaded.training_info().cv_accuracy, 0.96);
    EXPECT_EQ(loaded.training_info().config_yaml, "forest:\n  trees: 30\n");
    const auto before = ClassifyFeatures(model, set_->features);
    const auto after = ClassifyFeatures(loaded, set_->features);
    ASSERT_EQ(before.size(), after.size());
    for (std::size_t i = 0; i < before.size(); ++i) {
      EXPECT_EQ(before[i].class_name, after[i].class_name);
      EXPECT_EQ(before[i].per_class, after[i].per_class);
    }
  }
  EXPECT_LT(std::filesystem::file_size(dir / "model.yml.gz"), std::filesystem::file_size(dir / "model.yml"));
  // Compressed at zlib's level 9: the gzip header's XFL byte says "maximum compression" (2;
  // OpenCV's default level 3 writes 0), and no file other than the two models is left.
  const std::string gz = ReadFileToString(dir / "model.yml.gz");
  ASSERT_GT(gz.size(), 10u);
  EXPECT_EQ(static_cast<unsigned char>(gz[0]), 0x1f);
  EXPECT_EQ(static_cast<unsigned char>(gz[1]), 0x8b);
  EXPECT_EQ(static_cast<int>(gz[8]), 2);
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    ++files;
    EXPECT_THAT(entry.path().filename().string(), ::testing::AnyOf("model.yml", "model.yml.gz"));
  }
  EXPECT_EQ(files, 2);
}

TEST_F(SyntheticForest, ScoresAreVoteFractions) {
  const ForestModel model = TrainForest(*set_, FastFeatures(), SmallForest());
  for (const ClassScores& s : ClassifyFeatures(model, set_->features)) {
    ASSERT_EQ(s.per_class.size(), 3u);
    double sum = 0;
    for (double v : s.per_class) {
      EXPECT_GE(v, 0.0);
      // 30 trees: every fraction is a multiple of 1/30.
      EXPECT_NEAR(v * 30, std::round(v * 30), 1e-9);
      sum += v;
    }
    EXPECT_NEAR(sum, 1.0, 1e-9);
    EXPECT_DOUBLE_EQ(s.score, *std::max_element(s.per_class.begin(), s.per_class.end()));
  }
}

TEST_F(SyntheticForest, ClassifyObjectsMatchesFeaturesAndGuardsDegenerateObjects) {
  const ForestModel model = TrainForest(*set_, FastFeatures(), SmallForest());
  std::vector<PointCloud> clouds = {test::Cylinder(0.1, 5.0, 400, 777, 0.01),
                                    test::Plane(3.0, 2.0, 500, 778, 0.02), PointCloud{},
                                    test::FromPoints({{0, 0, 0}, {1, 1, 1}})};
  const auto scores = ClassifyObjects(model, clouds);
  ASSERT_EQ(scores.size(), 4u);
  EXPECT_EQ(scores[0].class_name, "pole");
  EXPECT_EQ(scores[1].class_name, "none");
  for (int i : {2, 3}) {
    EXPECT_EQ(scores[i].class_name, "none");
    EXPECT_EQ(scores[i].score, 1.0);
  }
  // Same answer in a different batch (features do not depend on the batch or thread).
  const auto alone = ClassifyObjects(model, {clouds[0]});
  EXPECT_EQ(alone[0].per_class, scores[0].per_class);
}

TEST_F(SyntheticForest, AConfigLongerThanFileStoragesStringLimitIsKept) {
  // FileStorage refuses strings over 4096 characters; the effective config is longer (adding
  // two projection options once made every 'train' fail to write its model).
  ForestModel model = TrainForest(*set_, FastFeatures(), SmallForest());
  std::string config;
  for (int i = 0; config.size() < 9000; ++i) config += "section:\n  key_" + std::to_string(i) + ": \"a \\\"b\\\" c\"\n";
  model.training_info().config_yaml = config;
  const auto dir = test::ScratchDir();
  SaveForestModel(model, dir / "model.yml");
  EXPECT_EQ(LoadForestModel(dir / "model.yml").training_info().config_yaml, config);
  // The shipped model was written before the pieces, with the config as one string.
  const std::string shipped =
      LoadForestModel(test::SourceDir() / "config" / "models" / "default.yml.gz").training_info().config_yaml;
  EXPECT_EQ(shipped.rfind("io:\n", 0), 0u);
  EXPECT_NE(shipped.find("\nprojection:\n"), std::string::npos);
}

TEST_F(SyntheticForest, ModelOfAnotherFeatureLayoutIsRefusedNamingTheFile) {
  const ForestModel model = TrainForest(*set_, FastFeatures(), SmallForest());
  const auto dir = test::ScratchDir();
  SaveForestModel(model, dir / "model.yml");
  std::string text = ReadFileToString(dir / "model.yml");
  const auto pos = text.find(FeatureLayout());
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, FeatureLayout().size(), "esf640+eigen7+geom6/v0");
  WriteFileAtomic(dir / "old.yml", text);
  try {
    LoadForestModel(dir / "old.yml");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_code(), 2);
    EXPECT_THAT(e.what(), HasSubstr((dir / "old.yml").string()));
    EXPECT_THAT(e.what(), HasSubstr("esf640+eigen7+geom6/v0"));
    EXPECT_THAT(e.what(), HasSubstr(FeatureLayout()));
  }
}

TEST_F(SyntheticForest, AModelDescribesObjectsWithTheProfileWidthItWasTrainedWith) {
  FeatureOptions median = FastFeatures();
  median.profile_width = "median";
  const ForestModel model = TrainForest(BuildTrainingSet(*objects_, median), median, SmallForest());
  const auto dir = test::ScratchDir();
  SaveForestModel(model, dir / "median.yml");
  const ForestModel loaded = LoadForestModel(dir / "median.yml");
  EXPECT_EQ(loaded.feature_options().profile_width, "median");
  // A post with a fence piece beside its lower half: its two feature rows differ, and the
  // loaded model scores it as the median features say, not the RMS ones.
  PointCloud post = test::Cylinder(0.06, 3.0, 600, 31);
  for (int i = 0; i < 150; ++i) {
    post.points.emplace_back(0.3f + 0.002f * static_cast<float>(i % 100), 0.1f,
                             0.01f * static_cast<float>(i % 120));
  }
  const std::vector<float> by_median = ComputeObjectFeatures(post, median);
  const std::vector<float> by_rms = ComputeObjectFeatures(post, FastFeatures());
  EXPECT_NE(by_median, by_rms);
  EXPECT_EQ(ClassifyObjects(loaded, {post})[0].per_class,
            ClassifyFeatures(loaded, by_median).per_class);

  // Models written before the setting have no key: they measured by RMS.
  std::string text = ReadFileToString(dir / "median.yml");
  const auto pos = text.find("profile_width");
  ASSERT_NE(pos, std::string::npos);
  const auto line = text.rfind('\n', pos) + 1, end = text.find('\n', pos);
  WriteFileAtomic(dir / "old.yml", text.substr(0, line) + text.substr(end + 1));
  EXPECT_EQ(LoadForestModel(dir / "old.yml").feature_options().profile_width, "rms");
  std::string bad = text;
  bad.replace(pos, end - pos, "profile_width: mean");
  WriteFileAtomic(dir / "bad.yml", bad);
  try {
    LoadForestModel(dir / "bad.yml");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_code(), 2);
    EXPECT_THAT(e.what(), HasSubstr((dir / "bad.yml").string()));
    EXPECT_THAT(e.what(), HasSubstr("profile_width 'mean'"));
  }
}

TEST(ForestModelFile, BadFilesAreInputErrorsNamingTheFile) {
  const auto dir = test::ScratchDir();
  WriteFileAtomic(dir / "other.yml", "%YAML:1.0\n---\nsomething: 1\n");
  WriteFileAtomic(dir / "garbage.yml", "\x01\x02 this is { not yaml [");
  WriteFileAtomic(dir / "empty.yml", "");
  for (const char* name : {"missing.yml", "other.yml", "garbage.yml", "empty.yml"}) {
    try {
      LoadForestModel(dir / name);
      ADD_FAILURE() << name << ": expected an error";
    } catch (const Error& e) {
      EXPECT_EQ(e.exit_code(), 2) << name;
      EXPECT_THAT(e.what(), HasSubstr((dir / name).string()));
    }
  }
}

TEST(ForestTraining, RefusesEmptyClassesAndWrongRows) {
  TrainingSet set;
  set.class_names = {"none", "pole"};
  set.features = {std::vector<float>(FeatureCount(), 0.0f)};
  set.labels = {0};
  EXPECT_THROW(TrainForest(set, {}, {}), Error);  // pole has no samples
  set.features.push_back(std::vector<float>(3, 0.0f));
  set.labels.push_back(1);
  EXPECT_THROW(TrainForest(set, {}, {}), Error);  // wrong row length
}

TEST(ForestTraining, AFourthClassNeedsOnlySamples) {
  const std::vector<LabelledObject> objects = SyntheticObjects(15, true, 7);
  const TrainingSet set = BuildTrainingSet(objects, FastFeatures());
  EXPECT_EQ(set.class_names, (std::vector<std::string>{"none", "pole", "tree", "car"}));
  const CrossValidationResult cv = CrossValidate(set, FastFeatures(), SmallForest(), 3);
  std::printf("%s", FormatCrossValidation(cv).c_str());
  EXPECT_GE(cv.accuracy, 0.85);
  EXPECT_GE(cv.recall[3], 0.8);

  const ForestModel model = TrainForest(set, FastFeatures(), SmallForest());
  const auto dir = test::ScratchDir();
  SaveForestModel(model, dir / "four.yml");
  const ForestModel loaded = LoadForestModel(dir / "four.yml");
  ASSERT_EQ(loaded.class_names().size(), 4u);
  const auto scores = ClassifyObjects(loaded, {test::BoxSurface({4.0, 1.7, 1.5}, 800, 31337)});
  EXPECT_EQ(scores[0].class_name, "car");
  EXPECT_EQ(scores[0].per_class.size(), 4u);
}

TEST(CrossValidation, GroupsNeverSplitAcrossFolds) {
  std::vector<LabelledObject> objects = SyntheticObjects(8, false, 3);
  // Pairs of objects share a group (as one object seen in two scans would).
  for (std::size_t i = 0; i < objects.size(); ++i) objects[i].group = "g" + std::to_string(i / 2);
  const TrainingSet set = BuildTrainingSet(objects, FastFeatures());
  const CrossValidationResult cv = CrossValidate(set, FastFeatures(), SmallForest(), 4);
  for (std::size_t i = 0; i + 1 < objects.size(); i += 2) {
    EXPECT_EQ(cv.fold_of_sample[i], cv.fold_of_sample[i + 1]);
  }
  EXPECT_THROW(CrossValidate(set, FastFeatures(), SmallForest(), 1), Error);
  EXPECT_THROW(CrossValidate(set, FastFeatures(), SmallForest(), 100), Error);
}

}  // namespace
}  // namespace landmarker

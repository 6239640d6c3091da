// The train and classify commands as a user runs them: exit codes, messages, outputs.
#include "landmarker/core/atomic_file.h"
#include "landmarker/io/cloud_io.h"

#include "../features/synthetic_shapes.h"
#include "test_support.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <random>

namespace landmarker {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

const std::vector<std::string> kFast = {"--set", "features.esf_samples=2000", "--set",
                                        "forest.trees=20", "--progress", "none"};

std::vector<std::string> With(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

// DIR/<class>/<n>.pcd for three (or four) shape classes.
fs::path WriteObjectFolder(const fs::path& dir, int per_class, bool with_hydrants) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < per_class; ++i) {
    const std::string n = std::to_string(i) + ".pcd";
    WriteCloud(dir / "pole" / n, test::Cylinder(0.08 + 0.1 * u(rng), 3 + 4 * u(rng), 300, rng(), 0.01));
    WriteCloud(dir / "tree" / n, test::Tree(1.5 + u(rng), 1.5 + u(rng), 800, rng()));
    WriteCloud(dir / "none" / n, test::Plane(2 + 3 * u(rng), 1 + 2 * u(rng), 500, rng(), 0.02));
    if (with_hydrants) {
      WriteCloud(dir / "hydrant" / n, test::Cylinder(0.25, 0.7 + 0.2 * u(rng), 300, rng(), 0.01));
    }
  }
  return dir;
}

class TrainedModel : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(test::ScratchDir());
    WriteObjectFolder(*dir_ / "objects", 12, false);
    const auto r = test::RunCli(With({"train", "--output", (*dir_ / "model.yml").string(),
                                      "--samples", "objects:" + (*dir_ / "objects").string(),
                                      "--cv", "3"},
                                     kFast));
    train_ = new test::CliResult(r);
  }
  static void TearDownTestSuite() {
    delete train_;
    delete dir_;
  }
  static fs::path* dir_;
  static test::CliResult* train_;
};
fs::path* TrainedModel::dir_ = nullptr;
test::CliResult* TrainedModel::train_ = nullptr;

TEST_F(TrainedModel, TrainReportsCrossValidationAndWritesTheModel) {
  ASSERT_EQ(train_->exit_code, 0) << train_->err;
  EXPECT_THAT(train_->out, HasSubstr("3-fold cross-validation"));
  EXPECT_THAT(train_->out, HasSubstr("accuracy"));
  EXPECT_THAT(train_->out, HasSubstr("36 samples"));
  EXPECT_TRUE(fs::exists(*dir_ / "model.yml"));
  const std::string model = ReadFileToString(*dir_ / "model.yml");
  EXPECT_THAT(model, HasSubstr("feature_layout"));
  EXPECT_THAT(model, HasSubstr("cv_accuracy"));
  EXPECT_THAT(model, HasSubstr("objects:"));
}

TEST_F(TrainedModel, ClassifyPrintsATableAndJson) {
  ASSERT_EQ(train_->exit_code, 0);
  const fs::path pole = *dir_ / "pole.pcd", wall = *dir_ / "wall.ply";
  WriteCloud(pole, test::Cylinder(0.1, 5.0, 300, 999, 0.01));
  WriteCloud(wall, test::Plane(4.0, 2.0, 600, 998, 0.02));
  const auto table = test::RunCli({"classify", "--model", (*dir_ / "model.yml").string(),
                                   pole.string(), wall.string()});
  ASSERT_EQ(table.exit_code, 0) << table.err;
  EXPECT_THAT(table.out, HasSubstr("none"));
  EXPECT_THAT(table.out, HasSubstr("pole.pcd  pole"));

  const auto json = test::RunCli({"classify", "--json", "--model", (*dir_ / "model.yml").string(),
                                  pole.string(), wall.string()});
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const auto j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j["classes"], (nlohmann::json{"none", "pole", "tree"}));
  ASSERT_EQ(j["results"].size(), 2u);
  EXPECT_EQ(j["results"][0]["class"], "pole");
  EXPECT_EQ(j["results"][1]["class"], "none");
  double sum = 0;
  for (const auto& [name, v] : j["results"][0]["scores"].items()) sum += v.get<double>();
  EXPECT_NEAR(sum, 1.0, 1e-9);
  EXPECT_EQ(j["results"][0]["num_points"], 300);
}

TEST_F(TrainedModel, ClassifyErrorsNameTheFile) {
  ASSERT_EQ(train_->exit_code, 0);
  const std::string model = (*dir_ / "model.yml").string();
  const auto missing = test::RunCli({"classify", "--model", model, "/nonexistent/x.pcd"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.err, HasSubstr("/nonexistent/x.pcd"));

  const auto no_files = test::RunCli({"classify", "--model", model});
  EXPECT_EQ(no_files.exit_code, 2);

  std::string text = ReadFileToString(model);
  const auto pos = text.find("esf640+");
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, 7, "esf320+");
  WriteFileAtomic(*dir_ / "old.yml", text);
  WriteCloud(*dir_ / "obj.pcd", test::Cylinder(0.1, 5.0, 300, 1));
  const auto old = test::RunCli({"classify", "--model", (*dir_ / "old.yml").string(),
                                 (*dir_ / "obj.pcd").string()});
  EXPECT_EQ(old.exit_code, 2);
  EXPECT_THAT(old.err, HasSubstr("old.yml"));
  EXPECT_THAT(old.err, HasSubstr("feature layout"));

  const auto not_model = test::RunCli({"classify", "--model", (*dir_ / "obj.pcd").string(),
                                       (*dir_ / "obj.pcd").string()});
  EXPECT_EQ(not_model.exit_code, 2);
  EXPECT_THAT(not_model.err, HasSubstr("obj.pcd"));
}

TEST(TrainCli, UsageAndInputErrors) {
  const auto dir = test::ScratchDir();
  const std::string out = (dir / "m.yml").string();
  auto run = [&](std::vector<std::string> args) { return test::RunCli(With(args, kFast)); };

  auto r = run({"train", "--output", out});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--samples"));

  r = run({"train", "--output", out, "--samples", "bogus:/x"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("KIND:PATH"));

  r = run({"train", "--output", out, "--samples", "dales:/nonexistent/dales"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("/nonexistent/dales"));

  WriteObjectFolder(dir / "objects", 3, false);
  r = run({"train", "--output", out, "--samples", "objects:" + (dir / "objects").string(), "--cv", "1"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--cv"));

  fs::create_directories(dir / "one" / "pole");
  WriteCloud(dir / "one" / "pole" / "a.pcd", test::Cylinder(0.1, 4, 200, 1));
  r = run({"train", "--output", out, "--samples", "objects:" + (dir / "one").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("two classes"));
  EXPECT_FALSE(fs::exists(out));  // nothing written on failure
}

TEST(TrainCli, AFourthClassFromAFolderEndsUpInTheModel) {
  const auto dir = test::ScratchDir();
  WriteObjectFolder(dir / "objects", 8, true);
  const auto r = test::RunCli(With({"train", "--output", (dir / "m.yml.gz").string(), "--samples",
                                    "objects:" + (dir / "objects").string()},
                                   kFast));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  WriteCloud(dir / "h.pcd", test::Cylinder(0.25, 0.8, 300, 4242, 0.01));
  const auto c = test::RunCli({"classify", "--json", "--model", (dir / "m.yml.gz").string(),
                               (dir / "h.pcd").string()});
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const auto j = nlohmann::json::parse(c.out);
  EXPECT_EQ(j["classes"], (nlohmann::json{"none", "pole", "tree", "hydrant"}));
  EXPECT_EQ(j["results"][0]["class"], "hydrant");
}

TEST(TrainCli, ThinnedCopiesAddASparserCopyOfEachObject) {
  const auto dir = test::ScratchDir();
  WriteObjectFolder(dir / "objects", 4, false);  // 12 objects of 300-800 points
  const auto r = test::RunCli(With({"train", "--output", (dir / "m.yml.gz").string(), "--samples",
                                    "objects:" + (dir / "objects").string(), "--set",
                                    "training.thinned_copies=2"},
                                   kFast));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("thinned copies (training.thinned_copies 2): 24 objects"));
  EXPECT_THAT(r.out, HasSubstr("(36 samples: none 12 pole 12 tree 12;"));
  const auto bad = test::RunCli(With({"train", "--output", (dir / "n.yml.gz").string(), "--samples",
                                      "objects:" + (dir / "objects").string(), "--set",
                                      "training.thinned_min_keep=1.5"},
                                     kFast));
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_THAT(bad.err, HasSubstr("training.thinned_min_keep"));
  EXPECT_FALSE(fs::exists(dir / "n.yml.gz"));
}

TEST(ClassifyCli, ShippedModelLoadsAndClassifies) {
  const fs::path shipped = test::SourceDir() / "config" / "models" / "default.yml.gz";
  if (!fs::exists(shipped)) GTEST_SKIP() << "no shipped model at " << shipped;
  const auto dir = test::ScratchDir();
  WriteCloud(dir / "pole.pcd", test::Cylinder(0.1, 2.5, 200, 7, 0.01));
  const auto r = test::RunCli({"classify", "--json", (dir / "pole.pcd").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["classes"][0], "none");
  EXPECT_EQ(j["results"].size(), 1u);
}

}  // namespace
}  // namespace landmarker

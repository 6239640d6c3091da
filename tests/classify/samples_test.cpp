#include "landmarker/classify/cross_validation.h"
#include "landmarker/classify/training_samples.h"
#include "landmarker/core/atomic_file.h"
#include "landmarker/core/error.h"
#include "landmarker/io/cloud_io.h"

#include "../features/synthetic_shapes.h"
#include "../segmentation/scenes.h"
#include "landmarker/io/landmarks_json.h"
#include "test_support.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <map>

namespace landmarker {
namespace {

using ::testing::HasSubstr;

std::map<std::string, int> CountClasses(const std::vector<LabelledObject>& objects) {
  std::map<std::string, int> count;
  for (const auto& o : objects) ++count[o.class_name];
  return count;
}

TEST(SampleSpec, ParsesKindsAndAliases) {
  EXPECT_EQ(ParseSampleSpec("dales:/a/b").kind, "dales");
  EXPECT_EQ(ParseSampleSpec("dales:/a/b").path, "/a/b");
  EXPECT_EQ(ParseSampleSpec("semantickitti:x").kind, "scans");
  EXPECT_EQ(ParseSampleSpec("sim:x").kind, "scans");
  EXPECT_EQ(ParseSampleSpec("clusters:d/clusters.csv").kind, "clusters");
  const SampleSpec stepped = ParseSampleSpec("sim:/data/drive@4");
  EXPECT_EQ(stepped.path, "/data/drive");
  EXPECT_EQ(stepped.scan_step, 4);
  EXPECT_EQ(ParseSampleSpec("scans:/a@b/c").path, "/a@b/c");  // '@' inside the path stays
  EXPECT_EQ(ParseSampleSpec("scans:/a/c").scan_step, 0);
  for (const char* bad : {"", "dales", "dales:", "foo:/x", "/just/a/path"}) {
    try {
      ParseSampleSpec(bad);
      ADD_FAILURE() << bad;
    } catch (const Error& e) {
      EXPECT_EQ(e.exit_code(), 2);
      EXPECT_THAT(e.what(), HasSubstr("KIND:PATH"));
    }
  }
  EXPECT_THROW(ParseSampleSpec("sim:/data/drive@0"), Error);
  EXPECT_THROW(ParseSampleSpec("sim:/data/drive@x"), Error);
}

TEST(SampleLabels, DalesIndexMapping) {
  EXPECT_EQ(DalesClass(0), "none");
  EXPECT_EQ(DalesClass(150), "none");
  EXPECT_EQ(DalesClass(299), "none");
  EXPECT_EQ(DalesClass(300), "pole");
  EXPECT_EQ(DalesClass(399), "pole");
  EXPECT_EQ(DalesClass(400), "tree");
  EXPECT_EQ(DalesClass(499), "tree");
  EXPECT_EQ(DalesClass(500), "");
}

TEST(SampleLabels, MajorityOfSemanticKittiLabels) {
  SampleOptions o;  // purity 0.5, 5 trunk points
  auto labels = [](std::initializer_list<std::pair<std::uint32_t, int>> parts) {
    std::vector<std::uint32_t> v;
    for (auto [semantic, n] : parts)
      for (int i = 0; i < n; ++i) v.push_back(semantic | (7u << 16));  // instance bits ignored
    return v;
  };
  EXPECT_EQ(ClassFromSemanticLabels(labels({{80, 30}, {81, 10}}), o), "pole");
  EXPECT_EQ(ClassFromSemanticLabels(labels({{81, 60}, {50, 40}}), o), "pole");
  EXPECT_EQ(ClassFromSemanticLabels(labels({{71, 20}, {70, 80}}), o), "tree");
  // A crown without its trunk is vegetation: none.
  EXPECT_EQ(ClassFromSemanticLabels(labels({{71, 3}, {70, 97}}), o), "none");
  EXPECT_EQ(ClassFromSemanticLabels(labels({{70, 100}}), o), "none");
  EXPECT_EQ(ClassFromSemanticLabels(labels({{50, 70}, {80, 30}}), o), "none");
  // No class reaches the purity: ambiguous.
  EXPECT_EQ(ClassFromSemanticLabels(labels({{80, 40}, {71, 30}, {50, 30}}), o), "");
  EXPECT_EQ(ClassFromSemanticLabels({}, o), "");
}

TEST(Samples, ObjectFoldersGiveTheirClassNames) {
  const auto dir = test::ScratchDir();
  WriteCloud(dir / "pole" / "a.pcd", test::Cylinder(0.1, 4, 200, 1));
  WriteCloud(dir / "pole" / "b.ply", test::Cylinder(0.1, 3, 200, 2));
  WriteCloud(dir / "Hydrant" / "c.pcd", test::Cylinder(0.2, 0.8, 200, 3));
  std::ofstream(dir / "pole" / "notes.md") << "not a cloud\n";
  const auto objects = LoadSamples(ParseSampleSpec("objects:" + dir.string()), {});
  EXPECT_EQ(CountClasses(objects), (std::map<std::string, int>{{"hydrant", 1}, {"pole", 2}}));
  EXPECT_NE(objects[0].group, objects[1].group);
}

TEST(Samples, DalesFolderUsesFileIndices) {
  const auto dir = test::ScratchDir();
  auto write_xyz = [&](const std::string& name, const PointCloud& c) {
    std::ofstream out(dir / name);
    for (const auto& p : c.points) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  };
  write_xyz("000.xyz", test::BoxSurface({10, 10, 5}, 300, 1));
  write_xyz("305.xyz", test::Cylinder(0.1, 6, 100, 2));
  write_xyz("412.xyz", test::Tree(2, 2, 300, 3));
  write_xyz("readme.txt", test::Cylinder(0.1, 6, 10, 4));  // no index: skipped
  const auto objects = LoadSamples(ParseSampleSpec("dales:" + dir.string()), {});
  EXPECT_EQ(CountClasses(objects), (std::map<std::string, int>{{"none", 1}, {"pole", 1}, {"tree", 1}}));
}

TEST(Samples, CorrectedClustersCsvAndPcd) {
  const auto dir = test::ScratchDir();
  PointCloud clusters;
  ExtraChannel id{"cluster", {}}, cls{"class", {}};
  int n = 0;
  for (auto [cluster, cloud] : {std::pair{1, test::Cylinder(0.1, 4, 100, 1)},
                                std::pair{2, test::Tree(2, 2, 200, 2)},
                                std::pair{3, test::Plane(3, 2, 150, 3)}}) {
    for (const auto& p : cloud.points) {
      clusters.points.push_back(p + Eigen::Vector3f(10.0f * cluster, 0, 0));
      id.values.push_back(static_cast<float>(cluster));
      cls.values.push_back(0.0f);
      ++n;
    }
  }
  clusters.extra = {id, cls};
  WriteCloud(dir / "clusters.pcd", clusters);
  WriteFileAtomic(dir / "clusters.csv",
                  "cluster_id,class,score,num_points\n1,pole,0.9,100\n2,Tree,0.4,200\n3,?,0.5,150\n");
  const auto objects = LoadSamples(ParseSampleSpec("clusters:" + dir.string()), {});
  ASSERT_EQ(objects.size(), 2u);
  EXPECT_EQ(objects[0].class_name, "pole");
  EXPECT_EQ(objects[0].cloud.size(), 100u);
  EXPECT_EQ(objects[1].class_name, "tree");
  EXPECT_EQ(objects[1].cloud.size(), 200u);

  WriteFileAtomic(dir / "bad.csv", "cluster_id,class\nx,pole\n");
  try {
    LoadSamples(ParseSampleSpec("clusters:" + (dir / "bad.csv").string()), {});
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("bad.csv"));
    EXPECT_THAT(e.what(), HasSubstr("row 2"));
  }
}

TEST(Samples, MissingOrEmptySourcesAreInputErrors) {
  const auto dir = test::ScratchDir();
  for (const std::string& spec : {"dales:" + (dir / "nope").string(), "objects:" + dir.string(),
                                 "scans:" + dir.string()}) {
    try {
      LoadSamples(ParseSampleSpec(spec), {});
      ADD_FAILURE() << spec;
    } catch (const Error& e) {
      EXPECT_EQ(e.exit_code(), 2) << spec;
      EXPECT_THAT(e.what(), HasSubstr(dir.string()));
    }
  }
}

// A synthetic labelled scan: ground, a wall, a pole and a tree, with SemanticKITTI labels,
// written in the SemanticKITTI layout.
void WriteLabelledScan(const std::filesystem::path& dir, int index) {
  std::mt19937_64 rng(100 + index);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  PointCloud scan;
  std::vector<std::uint32_t> labels;
  auto add = [&](const PointCloud& part, Eigen::Vector3f offset, std::uint32_t label) {
    for (const auto& p : part.points) {
      scan.points.push_back(p + offset);
      labels.push_back(label);
    }
  };
  PointCloud ground;
  for (int i = 0; i < 20000; ++i) ground.points.emplace_back(40 * u(rng) - 20, 40 * u(rng) - 20, -1.7f);
  add(ground, {0, 0, 0}, 40);
  add(test::Cylinder(0.1, 4.0, 600, 10 + index, 0.005), {5, 3, -1.7f}, 80);
  PointCloud trunk = test::Cylinder(0.2, 2.5, 500, 20 + index, 0.005);
  add(trunk, {-6, 4, -1.7f}, 71);
  add(test::Sphere(2.0, 2500, 30 + index, Eigen::Vector3d(0, 0, 4.0), 0.2), {-6, 4, -1.7f}, 70);
  add(test::Plane(8.0, 3.0, 6000, 40 + index, 0.01), {-4, -8, -1.7f}, 50);
  scan.intensity.assign(scan.size(), 0.0f);
  char name[16];
  std::snprintf(name, sizeof name, "%06d", index);
  WriteCloud(dir / "velodyne" / (std::string(name) + ".bin"), scan);
  std::string bytes(labels.size() * 4, '\0');
  std::memcpy(bytes.data(), labels.data(), bytes.size());
  WriteFileAtomic(dir / "labels" / (std::string(name) + ".label"), bytes);
}

TEST(Samples, LabelledScansGiveFrontEndClustersWithMajorityLabels) {
  const auto dir = test::ScratchDir();
  WriteLabelledScan(dir, 0);
  WriteLabelledScan(dir, 1);
  const auto objects = LoadSamples(ParseSampleSpec("scans:" + dir.string()), {});
  const auto count = CountClasses(objects);
  EXPECT_EQ(count.count("pole") ? count.at("pole") : 0, 2) << objects.size();
  EXPECT_EQ(count.count("tree") ? count.at("tree") : 0, 2);
  // The pole seen in both scans is one CV group.
  std::vector<std::string> pole_groups;
  for (const auto& o : objects) if (o.class_name == "pole") pole_groups.push_back(o.group);
  ASSERT_EQ(pole_groups.size(), 2u);
  EXPECT_EQ(pole_groups[0], pole_groups[1]);

  const auto instances = LoadSamples(ParseSampleSpec("instances:" + dir.string()), {});
  EXPECT_EQ(CountClasses(instances), (std::map<std::string, int>{{"pole", 2}, {"tree", 2}}));
}

TEST(SampleLabels, ClustersMatchGroundTruthOneToOneClosestFirst) {
  const std::vector<Eigen::Vector2d> clusters = {{0.0, 0.0}, {0.3, 0.0}, {5.0, 5.0}, {9.0, 0.0}};
  const std::vector<Eigen::Vector2d> truth = {{0.25, 0.0}, {5.5, 5.0}, {20.0, 0.0}};
  const auto labels = LabelClustersByPositions(clusters, truth, {"pole", "tree", "pole"}, 1.0);
  // (0.3, 0) is the closer of the two fragments: the other one is "none", like an eval FP.
  EXPECT_EQ(labels, (std::vector<std::string>{"none", "pole", "tree", "none"}));
  // Beyond max_distance no match: the tree 0.5 m off is none at 0.1 m.
  EXPECT_EQ(LabelClustersByPositions(clusters, truth, {"pole", "tree", "pole"}, 0.1),
            (std::vector<std::string>{"none", "pole", "none", "none"}));
  EXPECT_EQ(LabelClustersByPositions(clusters, {}, {}, 1.0), std::vector<std::string>(4, "none"));
}

TEST(Samples, MapWithGroundTruthGivesCandidatesLabelledByPosition) {
  const auto dir = test::ScratchDir();
  PointCloud map;
  test::AddPlane(map.points, -8, 8, -8, 8, 0.0, 0.08, 0.01, 1);
  test::AddCylinder(map.points, -2, 1, 0.1, 0.05, 5.0, 0.05, 16, 0.003, 3);  // the pole
  test::AddCylinder(map.points, 3, -3, 0.15, 0.05, 3.0, 0.05, 16, 0.003, 4);  // not in the truth
  map.origin = {100.0, 200.0, 0.0};
  WriteCloud(dir / "map.pcd", map);
  LandmarkSet truth;
  Landmark pole;
  pole.id = 1;
  pole.class_name = "pole";
  pole.centroid = {98.0, 201.0, 2.5};  // map frame: the cloud's origin applied
  truth.landmarks.push_back(pole);
  std::filesystem::create_directories(dir / "ground_truth");
  WriteLandmarksJson(dir / "ground_truth" / "landmarks.json", truth);

  const SampleSpec spec = ParseSampleSpec("map:" + (dir / "map.pcd").string());
  EXPECT_EQ(spec.kind, "map");
  const auto objects = LoadSamples(spec, {});
  EXPECT_EQ(CountClasses(objects), (std::map<std::string, int>{{"none", 1}, {"pole", 1}}));
  for (const auto& o : objects) {
    if (o.class_name == "pole") {
      EXPECT_GT(o.cloud.size(), 1000u);
    }
  }
  // Without its ground truth a map is no sample.
  std::filesystem::remove(dir / "ground_truth" / "landmarks.json");
  try {
    LoadSamples(spec, {});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_code(), 2);
    EXPECT_THAT(e.what(), HasSubstr("landmarks.json"));
  }
}

TEST(Samples, MapTruthOfClassIgnoreDropsItsCandidate) {
  // A hand-labelled real scan: the person marks what they could not check as "ignore", so it
  // is left out instead of being taught as none.
  const auto dir = test::ScratchDir();
  PointCloud scan;
  test::AddPlane(scan.points, -8, 8, -8, 8, 0.0, 0.08, 0.01, 1);
  test::AddCylinder(scan.points, -2, 1, 0.1, 0.05, 5.0, 0.05, 16, 0.003, 3);  // the pole
  test::AddCylinder(scan.points, 3, -3, 0.15, 0.05, 3.0, 0.05, 16, 0.003, 4);  // unchecked
  test::AddCylinder(scan.points, -4, -5, 0.12, 0.05, 3.0, 0.05, 16, 0.003, 5);  // checked: none
  WriteCloud(dir / "scan.pcd", scan);
  LandmarkSet truth;
  Landmark pole;
  pole.id = 1;
  pole.class_name = "pole";
  pole.centroid = {-2.0, 1.0, 2.5};
  Landmark unchecked;
  unchecked.id = 2;
  unchecked.class_name = kIgnoreClass;
  unchecked.centroid = {3.1, -2.9, 1.5};
  truth.landmarks = {pole, unchecked};
  std::filesystem::create_directories(dir / "ground_truth");
  WriteLandmarksJson(dir / "ground_truth" / "landmarks.json", truth);

  const auto objects = LoadSamples(ParseSampleSpec("map:" + (dir / "scan.pcd").string()), {});
  EXPECT_EQ(CountClasses(objects), (std::map<std::string, int>{{"none", 1}, {"pole", 1}}));
  for (const auto& o : objects) {
    EXPECT_NE(o.class_name, kIgnoreClass);
    if (o.class_name == "none") {
      EXPECT_THAT(o.source, HasSubstr("scan.pcd#cluster"));
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (const auto& p : o.cloud.points) mean += p.cast<double>();
      mean /= static_cast<double>(o.cloud.size());
      EXPECT_NEAR(mean.x(), -4.0, 0.2);  // the checked cylinder, not the ignored one
      EXPECT_NEAR(mean.y(), -5.0, 0.2);
    }
  }
}

TEST(Samples, LabelCountMismatchNamesTheLabelFile) {
  const auto dir = test::ScratchDir();
  WriteLabelledScan(dir, 0);
  WriteFileAtomic(dir / "labels" / "000000.label", std::string(12, '\0'));
  try {
    LoadSamples(ParseSampleSpec("scans:" + dir.string()), {});
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("000000.label"));
  }
}

// Real data: DALES objects (aerial LiDAR), 5-fold cross-validation of pole / tree / other.
TEST(RealData, DalesObjectsCrossValidation) {
  LANDMARKER_REQUIRE_DATA(dir, "dales_objects");
  const auto objects = LoadSamples(ParseSampleSpec("dales:" + dir.string()), {});
  const auto count = CountClasses(objects);
  EXPECT_GE(count.at("pole"), 60);
  EXPECT_GE(count.at("tree"), 60);
  FeatureOptions features;
  features.esf_samples = 8000;
  ForestOptions forest;
  forest.trees = 60;
  const TrainingSet set = BuildTrainingSet(objects, features);
  const CrossValidationResult cv = CrossValidate(set, features, forest, 5);
  std::printf("%s", FormatCrossValidation(cv).c_str());
  EXPECT_GE(cv.accuracy, 0.85);
  EXPECT_GE(cv.recall[1], 0.8);  // pole
  EXPECT_GE(cv.recall[2], 0.8);  // tree
}

}  // namespace
}  // namespace landmarker

#include "landmarker/pipeline/detect.h"

#include "landmarker/classify/forest.h"

#include "../segmentation/scenes.h"
#include "landmarker/core/error.h"
#include "landmarker/core/atomic_file.h"
#include "landmarker/io/cloud_io.h"
#include "landmarker/pipeline/detect_outputs.h"
#include "test_support.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <fstream>
#include <sstream>

namespace landmarker {
namespace {

namespace fs = std::filesystem;

/// Ground, a wall, a 5 m pole at (-2, 1) and a 1.2 m bollard at (2, -3).
PointCloud StreetScene() {
  PointCloud map;
  test::AddPlane(map.points, -8, 8, -8, 8, 0.0, 0.08, 0.01, 1);
  test::AddWall(map.points, 4.0, -8, 8, 0.0, 4.0, 0.08, 0.01, 2);
  test::AddCylinder(map.points, -2, 1, 0.1, 0.05, 5.0, 0.05, 16, 0.003, 3);
  test::AddCylinder(map.points, 2, -3, 0.1, 0.05, 1.2, 0.05, 16, 0.003, 4);
  return map;
}

DetectionOptions Rules() {
  DetectionOptions options;
  options.detect.method = "rules";
  return options;
}

TEST(Detect, RulesFindThePoleNotTheBollard) {
  const PointCloud map = StreetScene();
  const DetectionResult result = DetectLandmarks(map, Rules(), nullptr);
  EXPECT_EQ(result.method, "rules");
  EXPECT_EQ(result.class_names, std::vector<std::string>{"pole"});
  ASSERT_EQ(result.landmarks.landmarks.size(), 1u);
  const Landmark& pole = result.landmarks.landmarks[0];
  EXPECT_EQ(pole.id, 1);
  EXPECT_EQ(pole.class_name, "pole");
  EXPECT_NEAR(pole.centroid.x(), -2.0, 0.03);
  EXPECT_NEAR(pole.centroid.y(), 1.0, 0.03);
  EXPECT_NEAR(pole.height, 5.0, 0.15);
  EXPECT_NEAR(pole.diameter, 0.2, 0.03);
  EXPECT_NEAR(pole.base.z(), 0.0, 0.05);
  ASSERT_GE(pole.cluster_id, 1);
  EXPECT_EQ(result.decisions[static_cast<std::size_t>(pole.cluster_id - 1)].class_index, 0);
  EXPECT_EQ(result.decisions.size(), result.segmentation.clusters.size());
}

// Ground and a 5 m pole of radius `radius` at (cx, cy) seen from +x only: rings of points
// over +-80 degrees around the +x direction, as one side of a drive sees it.
PointCloud HalfSeenPoleScene(double cx, double cy, double radius) {
  PointCloud map;
  test::AddPlane(map.points, -8, 8, -8, 8, 0.0, 0.08, 0.01, 1);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> noise(-0.005, 0.005);
  for (double z = 0.05; z < 5.0; z += 0.05) {
    for (int k = 0; k <= 16; ++k) {
      const double a = (-80.0 + 10.0 * k) * M_PI / 180.0, r = radius + noise(rng);
      map.points.emplace_back(cx + r * std::cos(a), cy + r * std::sin(a), z);
    }
  }
  return map;
}

TEST(Detect, LandmarksStandOnTheAxisOfTheirStem) {
  // The mean of one side's points lies 2r/pi = 0.08 m off the axis toward the sensor; the
  // stem circle's centre is on it, and its diameter is the pole's.
  const PointCloud map = HalfSeenPoleScene(-2.0, 1.0, 0.125);
  const DetectionResult on = DetectLandmarks(map, Rules(), nullptr);
  ASSERT_EQ(on.landmarks.landmarks.size(), 1u);
  const Landmark& pole = on.landmarks.landmarks[0];
  EXPECT_NEAR(pole.centroid.x(), -2.0, 0.01);
  EXPECT_NEAR(pole.centroid.y(), 1.0, 0.01);
  EXPECT_NEAR(pole.base.x(), -2.0, 0.01);
  EXPECT_NEAR(pole.base.y(), 1.0, 0.01);
  EXPECT_NEAR(pole.diameter, 0.25, 0.01);
  EXPECT_NEAR(pole.height, 5.0, 0.15);

  DetectionOptions off = Rules();
  off.detect.stem_position = false;
  const DetectionResult mean = DetectLandmarks(map, off, nullptr);
  ASSERT_EQ(mean.landmarks.landmarks.size(), 1u);
  EXPECT_GT(mean.landmarks.landmarks[0].centroid.x(), -2.0 + 0.06);

  // A circle over a shorter arc than stem_min_arc_deg is not trusted.
  DetectionOptions strict = Rules();
  strict.detect.stem_min_arc_deg = 200.0;
  const DetectionResult untrusted = DetectLandmarks(map, strict, nullptr);
  ASSERT_EQ(untrusted.landmarks.landmarks.size(), 1u);
  EXPECT_GT(untrusted.landmarks.landmarks[0].centroid.x(), -2.0 + 0.06);
}

// A forest that cannot tell objects apart: every sample has the same features, so every tree
// is a single leaf and every object gets the majority class with all the votes.
ForestModel ForestThatAlwaysSays(int majority) {
  TrainingSet set;
  set.class_names = {"none", "pole", "tree"};
  set.labels = {0, 1, 2};  // every class needs a sample
  set.labels.insert(set.labels.end(), 10, majority);
  set.features.assign(set.labels.size(), std::vector<float>(FeatureCount(), 0.0f));
  ForestOptions forest;
  forest.trees = 5;
  forest.balance_classes = false;  // balanced priors would make the three classes tie
  return TrainForest(set, FeatureOptions{}, forest);
}

DetectionOptions RulePoles(const std::string& mode) {
  DetectionOptions options;
  options.detect.rule_poles = mode;
  return options;
}

const ClusterDecision& DecisionAt(const DetectionResult& r, double x, double y) {
  for (std::size_t c = 0; c < r.decisions.size(); ++c) {
    const Eigen::Vector3d& p = r.segmentation.clusters[c].geometry.centroid;
    if (std::hypot(p.x() - x, p.y() - y) < 0.3) return r.decisions[c];
  }
  throw std::runtime_error("no cluster there");
}

TEST(Detect, RulePolesTurnWhatTheForestRejectsIntoPoles) {
  const PointCloud map = StreetScene();
  const ForestModel none = ForestThatAlwaysSays(0);
  EXPECT_TRUE(DetectLandmarks(map, RulePoles("off"), &none).landmarks.landmarks.empty());

  const DetectionResult r = DetectLandmarks(map, RulePoles("none"), &none);
  ASSERT_EQ(r.landmarks.landmarks.size(), 1u);
  const Landmark& pole = r.landmarks.landmarks[0];
  EXPECT_EQ(pole.class_name, "pole");
  EXPECT_NEAR(pole.centroid.x(), -2.0, 0.03);
  EXPECT_NEAR(pole.centroid.y(), 1.0, 0.03);
  EXPECT_DOUBLE_EQ(pole.score, 0.0);  // the forest's pole vote, not the rules' certainty
  EXPECT_TRUE(DecisionAt(r, -2, 1).by_rules);
  EXPECT_FALSE(DecisionAt(r, 2, -3).by_rules);  // the bollard fails the rules
  EXPECT_EQ(DecisionAt(r, 2, -3).class_name, "none");
  EXPECT_THAT(ClusterCsv(r), ::testing::HasSubstr(",rule_pole,"));
}

TEST(Detect, RulePolesOverrideOtherClassesOnlyInModeAny) {
  const PointCloud map = StreetScene();
  const ForestModel tree = ForestThatAlwaysSays(2);
  for (const std::string mode : {"off", "none"}) {
    const DetectionResult r = DetectLandmarks(map, RulePoles(mode), &tree);
    EXPECT_EQ(DecisionAt(r, -2, 1).class_name, "tree") << mode;
    EXPECT_FALSE(DecisionAt(r, -2, 1).by_rules) << mode;
  }
  const DetectionResult any = DetectLandmarks(map, RulePoles("any"), &tree);
  EXPECT_EQ(DecisionAt(any, -2, 1).class_name, "pole");
  EXPECT_TRUE(DecisionAt(any, -2, 1).by_rules);
  EXPECT_EQ(DecisionAt(any, 2, -3).class_name, "tree");  // the bollard keeps the forest's class
}

TEST(Detect, CandidatesAreEveryClusterTheForestJudgedWithItsDecision) {
  // What a person reviews to correct clusters.csv: the forest's rejects too, under their
  // cluster ids, and nothing the filter dropped (the 16 m wide ground).
  const PointCloud map = StreetScene();
  const ForestModel none = ForestThatAlwaysSays(0);
  const DetectionResult r = DetectLandmarks(map, RulePoles("none"), &none);
  std::vector<int> judged;
  for (const ClusterDecision& d : r.decisions) {
    if (d.candidate) judged.push_back(d.cluster_id);
  }
  ASSERT_GE(judged.size(), 2u);  // the pole, the bollard, parts of the wall
  ASSERT_LT(judged.size(), r.decisions.size());
  ASSERT_EQ(r.candidates.landmarks.size(), judged.size());
  for (std::size_t k = 0; k < judged.size(); ++k) {
    const Landmark& c = r.candidates.landmarks[k];
    const ClusterDecision& d = r.decisions[static_cast<std::size_t>(judged[k] - 1)];
    EXPECT_EQ(c.id, judged[k]);
    EXPECT_EQ(c.cluster_id, judged[k]);
    EXPECT_EQ(c.class_name, d.class_name);
    EXPECT_DOUBLE_EQ(c.score, d.score);
  }
  ASSERT_EQ(r.landmarks.landmarks.size(), 1u);
  const Landmark& pole = r.landmarks.landmarks[0];
  const auto same = std::find_if(r.candidates.landmarks.begin(), r.candidates.landmarks.end(),
                                 [&](const Landmark& c) { return c.cluster_id == pole.cluster_id; });
  ASSERT_NE(same, r.candidates.landmarks.end());
  EXPECT_EQ(same->class_name, "pole");
  EXPECT_EQ(same->centroid, pole.centroid);  // on its stem, as in landmarks.json
  EXPECT_EQ(same->diameter, pole.diameter);
  EXPECT_EQ(DecisionAt(r, 2, -3).class_name, "none");
  EXPECT_EQ(std::count_if(r.candidates.landmarks.begin(), r.candidates.landmarks.end(),
                          [](const Landmark& c) { return c.class_name == "none"; }),
            static_cast<long>(judged.size()) - 1);
}

// Ground and a 5 m trunk of radius 0.25 m at (-2, 1) seen from two places: its front over
// 100 deg, its back over 60 deg up to 2 m, 0.38 m apart at the closest, beyond the clustering
// tolerance: two clusters of one trunk (simulated drive 3 has such a pair).
PointCloud TrunkSeenFromTwoSides() {
  PointCloud map;
  test::AddPlane(map.points, -8, 8, -8, 8, 0.0, 0.08, 0.01, 1);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> noise(-0.005, 0.005);
  for (double z = 0.05; z < 5.0; z += 0.05) {
    for (double deg = -50.0; deg <= 210.0 + 1e-9; deg += 5.0) {
      if (deg > 50.0 && (deg < 150.0 || z > 2.0)) continue;
      const double a = deg * M_PI / 180.0, r = 0.25 + noise(rng);
      map.points.emplace_back(-2.0 + r * std::cos(a), 1.0 + r * std::sin(a), z);
    }
  }
  return map;
}

TEST(Detect, APieceOfATrunkStandingInItsStemIsNoLandmarkOfItsOwn) {
  const PointCloud map = TrunkSeenFromTwoSides();
  const ForestModel pole = ForestThatAlwaysSays(1);
  DetectionOptions options;
  options.detect.drop_stem_pieces = false;
  const DetectionResult both = DetectLandmarks(map, options, &pole);
  ASSERT_EQ(both.segmentation.clusters.size(), 2u);
  ASSERT_EQ(both.landmarks.landmarks.size(), 2u);  // the two sides, each a landmark
  options.detect.drop_stem_pieces = true;
  const DetectionResult one = DetectLandmarks(map, options, &pole);
  ASSERT_EQ(one.landmarks.landmarks.size(), 1u);
  const Landmark& trunk = one.landmarks.landmarks[0];
  EXPECT_EQ(trunk.id, 1);
  EXPECT_NEAR(trunk.base.x(), -2.0, 0.02);  // the front, whose stem circle fits
  EXPECT_NEAR(trunk.diameter, 0.5, 0.02);
  int pieces = 0;
  for (const ClusterDecision& d : one.decisions) {
    if (d.piece_of == 0) continue;
    ++pieces;
    EXPECT_EQ(d.piece_of, trunk.cluster_id);
    EXPECT_EQ(d.class_name, "pole");  // what the forest said stays in clusters.csv
  }
  EXPECT_EQ(pieces, 1);
  EXPECT_THAT(ClusterCsv(one), ::testing::HasSubstr(",stem_piece,"));
}

TEST(Detect, TwinPostsAreNotStemPieces) {
  // Two sign posts 0.5 m apart (seq 07 has such pairs): each is a landmark.
  PointCloud map;
  test::AddPlane(map.points, -8, 8, -8, 8, 0.0, 0.08, 0.01, 1);
  test::AddCylinder(map.points, -2, 1, 0.05, 0.05, 4.0, 0.05, 16, 0.003, 3);
  test::AddCylinder(map.points, -2, 1.5, 0.05, 0.05, 3.5, 0.05, 16, 0.003, 4);
  const DetectionResult r = DetectLandmarks(map, Rules(), nullptr);
  EXPECT_EQ(r.landmarks.landmarks.size(), 2u);
  for (const ClusterDecision& d : r.decisions) EXPECT_EQ(d.piece_of, 0);
}

TEST(Detect, ForestWithoutModelIsAnError) {
  DetectionOptions options;
  try {
    DetectLandmarks(StreetScene(), options, nullptr);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_code(), 2);
  }
}

TEST(Detect, OptionCheckFindsCrossFieldProblems) {
  DetectionOptions options;
  options.segmentation.don.radius_large = 0.1;
  options.segmentation.clustering.max_points = 5;
  const auto problems = options.Check();
  EXPECT_THAT(problems, ::testing::Contains(::testing::HasSubstr("don.radius_large")));
  EXPECT_THAT(problems, ::testing::Contains(::testing::HasSubstr("clustering.max_points")));
}

TEST(DetectOutputs, ClustersCsvEndsWithTheForestsVotesPerClass) {
  const PointCloud map = StreetScene();
  const ForestModel tree = ForestThatAlwaysSays(2);
  const DetectionResult result = DetectLandmarks(map, RulePoles("off"), &tree);
  const std::string csv = ClusterCsv(result);
  std::stringstream lines(csv);
  std::string header;
  std::getline(lines, header);
  std::string fixed;
  for (const auto& c : kClusterCsvColumns) fixed += (fixed.empty() ? "" : ",") + c;
  EXPECT_EQ(header, fixed + ",vote_none,vote_pole,vote_tree");
  std::size_t rows = 0, voted = 0;
  for (std::string line; std::getline(lines, line); ++rows) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    if (line.back() == ',') cells.emplace_back();  // an empty last cell
    ASSERT_EQ(cells.size(), kClusterCsvColumns.size() + 3) << line;
    const ClusterDecision& d = result.decisions[rows];
    if (d.per_class.empty()) {  // filtered: the forest never saw it
      EXPECT_EQ(cells[cells.size() - 3] + cells[cells.size() - 2] + cells.back(), "") << line;
      continue;
    }
    ++voted;
    double sum = 0.0;
    for (std::size_t k = 0; k < 3; ++k) {
      const double vote = std::stod(cells[kClusterCsvColumns.size() + k]);
      EXPECT_NEAR(vote, d.per_class[k], 5e-4);
      sum += vote;
    }
    EXPECT_NEAR(sum, 1.0, 2e-3);
    EXPECT_GT(std::stod(cells.back()), 0.5) << "the forest says tree";
  }
  EXPECT_EQ(rows, result.decisions.size());
  EXPECT_GE(voted, 2u);
}

TEST(DetectOutputs, FilesAgreeWithTheResult) {
  PointCloud map = StreetScene();
  map.origin = {1000.0, 2000.0, 100.0};
  const DetectionResult result = DetectLandmarks(map, Rules(), nullptr);
  const fs::path dir = test::ScratchDir();
  const GeoPoint origin{49.0, 8.4, 110.0};
  WriteDetectionOutputs(dir, map, result, origin);

  const LandmarkSet landmarks = ReadLandmarksJson(dir / "landmarks.json");
  ASSERT_EQ(landmarks.landmarks.size(), 1u);
  ASSERT_TRUE(landmarks.origin.has_value());
  EXPECT_DOUBLE_EQ(landmarks.origin->latitude, 49.0);
  EXPECT_EQ(landmarks.map_offset, map.origin);
  const LandmarkSet candidates = ReadLandmarksJson(dir / "candidates.json");
  ASSERT_EQ(candidates.landmarks.size(), result.candidates.landmarks.size());
  EXPECT_EQ(candidates.landmarks.size(), result.segmentation.clusters.size());  // rules judge all
  ASSERT_TRUE(candidates.origin.has_value());
  EXPECT_EQ(candidates.map_offset, map.origin);
  for (std::size_t k = 0; k < candidates.landmarks.size(); ++k) {
    EXPECT_EQ(candidates.landmarks[k].id, result.candidates.landmarks[k].cluster_id);
    EXPECT_EQ(candidates.landmarks[k].class_name, result.candidates.landmarks[k].class_name);
  }

  const auto geojson = nlohmann::json::parse(ReadFileToString(dir / "landmarks.geojson"));
  ASSERT_EQ(geojson["features"].size(), 1u);
  const auto coordinates = geojson["features"][0]["geometry"]["coordinates"];
  const GeoPoint expected = GeodeticFromEnu(origin, landmarks.landmarks[0].centroid + map.origin);
  EXPECT_NEAR(coordinates[0].get<double>(), expected.longitude, 1e-9);
  EXPECT_NEAR(coordinates[1].get<double>(), expected.latitude, 1e-9);

  std::ifstream csv(dir / "clusters.csv");
  std::string header;
  std::getline(csv, header);
  std::string joined;
  for (const auto& c : kClusterCsvColumns) joined += (joined.empty() ? "" : ",") + c;
  EXPECT_EQ(header, joined);
  EXPECT_EQ(header.rfind("cluster_id,class,", 0), 0u);
  int rows = 0, poles = 0;
  for (std::string line; std::getline(csv, line); ++rows) {
    std::stringstream s(line);
    std::string id, cls;
    std::getline(s, id, ',');
    std::getline(s, cls, ',');
    EXPECT_EQ(std::stoi(id), rows + 1);
    poles += cls == "pole";
  }
  EXPECT_EQ(rows, static_cast<int>(result.segmentation.clusters.size()));
  EXPECT_EQ(poles, 1);

  const PointCloud clusters = ReadCloud(dir / "clusters.pcd");
  std::size_t total = 0;
  for (const auto& c : result.segmentation.clusters) total += c.indices.size();
  ASSERT_EQ(clusters.size(), total);
  EXPECT_NEAR((clusters.origin - map.origin).norm(), 0.0, 1e-6);
  const auto channel = [&](const std::string& name) -> const std::vector<float>* {
    for (const auto& e : clusters.extra) {
      if (e.name == name) return &e.values;
    }
    return nullptr;
  };
  ASSERT_NE(channel("cluster"), nullptr);
  ASSERT_NE(channel("class"), nullptr);
  const auto& cls = *channel("class");
  EXPECT_EQ(std::count(cls.begin(), cls.end(), 0.0f),
            static_cast<long>(result.segmentation.clusters[static_cast<std::size_t>(
                                  result.landmarks.landmarks[0].cluster_id - 1)].indices.size()));
  EXPECT_EQ(std::count(cls.begin(), cls.end(), 0.0f) + std::count(cls.begin(), cls.end(), -1.0f),
            static_cast<long>(cls.size()));
}

TEST(DetectOutputs, NoOriginNoGeoJson) {
  const fs::path dir = test::ScratchDir();
  WriteFileAtomic(dir / "landmarks.geojson", "stale");
  const PointCloud map = StreetScene();
  WriteDetectionOutputs(dir, map, DetectLandmarks(map, Rules(), nullptr), std::nullopt);
  EXPECT_FALSE(fs::exists(dir / "landmarks.geojson"));
  EXPECT_FALSE(ReadLandmarksJson(dir / "landmarks.json").origin.has_value());
}

TEST(DetectOutputs, MapOriginFromTheJsonBesideTheMap) {
  const fs::path dir = test::ScratchDir();
  EXPECT_FALSE(ReadMapOrigin(dir / "map.pcd").has_value());
  WriteFileAtomic(dir / "map.json", R"({"frame": "enu", "origin": {"latitude": 49.01, "longitude": 8.43, "altitude": 116.4}})");
  const auto origin = ReadMapOrigin(dir / "map.pcd");
  ASSERT_TRUE(origin.has_value());
  EXPECT_DOUBLE_EQ(origin->longitude, 8.43);
  WriteFileAtomic(dir / "other.json", R"({"origin": null})");
  EXPECT_FALSE(ReadMapOrigin(dir / "other.pcd").has_value());  // other.json wins over map.json
  WriteFileAtomic(dir / "bad.json", R"({"origin": {"latitude": "north"}})");
  EXPECT_THROW(ReadMapOrigin(dir / "bad.pcd"), Error);
}

}  // namespace
}  // namespace landmarker

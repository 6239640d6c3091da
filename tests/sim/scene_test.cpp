// The scene file and the generated street: YAML errors name the key, the shipped default file is
// the printed defaults, generation is deterministic per seed and different across seeds, and
// landmarks stand on the ground with the parts their kind promises.
#include "landmarker/core/atomic_file.h"
#include "landmarker/core/error.h"
#include "landmarker/sim/scene.h"
#include "landmarker/sim/scene_options.h"
#include "test_support.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <set>

namespace landmarker::sim {
namespace {

using ::testing::HasSubstr;

std::string SceneErrorOf(const std::string& yaml) {
  try {
    ParseSceneOptions(yaml, "scene.yaml");
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_code(), 2);
    return e.what();
  }
  ADD_FAILURE() << "expected an error for: " << yaml;
  return "";
}

TEST(SceneOptions, ShippedDefaultFileEqualsPrintedDefaults) {
  SceneOptions defaults;
  const std::string expected = SceneOptionsToYaml(defaults, /*comments=*/true);
  const std::string actual = ReadFileToString(test::SourceDir() / "datasets" / "street_default.yaml");
  EXPECT_EQ(actual, expected)
      << "regenerate with: build/landmarker simulate --print-scene > datasets/street_default.yaml";
}

TEST(SceneOptions, BadValuesNameTheKey) {
  EXPECT_THAT(SceneErrorOf("trees:\n  count: abc\n"),
              HasSubstr("scene.yaml: 'trees.count' must be a number in [0, 1000], got 'abc'"));
  EXPECT_THAT(SceneErrorOf("trees:\n  count: 2.5\n"),
              HasSubstr("'trees.count' must be an integer in [0, 1000]"));
  EXPECT_THAT(SceneErrorOf("poles:\n  lamp_posts: 5000\n"),
              HasSubstr("'poles.lamp_posts' is out of range [0, 1000]"));
  EXPECT_THAT(SceneErrorOf("street:\n  lenght: 100\n"), HasSubstr("unknown key 'street.lenght'"));
  EXPECT_THAT(SceneErrorOf("street:\n  lenght: 100\n"), HasSubstr("did you mean 'street.length'"));
  EXPECT_THAT(SceneErrorOf("trees:\n  min_height: 9\n  max_height: 5\n"),
              HasSubstr("trees.min_height (9) must not exceed trees.max_height (5)"));
  EXPECT_THAT(SceneErrorOf("trees: [1, 2]\n"), HasSubstr("'trees' must be a section"));
  EXPECT_THAT(SceneErrorOf("street: {length: 100}\ndrive: {start: 95}\n"), HasSubstr("drive.start"));
  EXPECT_THAT(SceneErrorOf("{{{"), HasSubstr("scene.yaml: not valid YAML"));
}

TEST(SceneOptions, PartialFileKeepsOtherDefaults) {
  const SceneOptions o = ParseSceneOptions("trees:\n  count: 3\n", "s.yaml");
  EXPECT_EQ(o.trees.count, 3);
  EXPECT_EQ(o.poles.lamp_posts, SceneOptions{}.poles.lamp_posts);
}

// The training script's varied street is the default street with more varied trees, nothing else.
TEST(SceneOptions, VariedTrainingStreetChangesOnlyTheTrees) {
  const std::filesystem::path file = test::SourceDir() / "datasets" / "street_varied.yaml";
  const SceneOptions varied = ParseSceneOptions(ReadFileToString(file), file.string());
  EXPECT_GT(varied.trees.staked_fraction, 0.0);
  EXPECT_GT(varied.trees.max_trunk_diameter, SceneOptions{}.trees.max_trunk_diameter);
  SceneOptions same_trees = varied, defaults;
  same_trees.trees = defaults.trees;
  EXPECT_EQ(SceneOptionsToYaml(same_trees, false), SceneOptionsToYaml(defaults, false));
}

SceneOptions SmallScene() {
  SceneOptions o;
  o.street.length = 140;
  return o;
}

TEST(SimScene, SameSeedSameSceneOtherSeedOtherLayout) {
  const SimScene a = GenerateScene(SmallScene(), 5);
  const SimScene b = GenerateScene(SmallScene(), 5);
  const SimScene c = GenerateScene(SmallScene(), 6);
  ASSERT_EQ(a.shapes.size(), b.shapes.size());
  for (std::size_t i = 0; i < a.shapes.size(); ++i) {
    ASSERT_EQ(a.shapes[i].p0, b.shapes[i].p0);
    ASSERT_EQ(a.shapes[i].extent, b.shapes[i].extent);
  }
  ASSERT_FALSE(c.landmarks.empty());
  int moved = 0;
  for (std::size_t i = 0; i < std::min(a.landmarks.size(), c.landmarks.size()); ++i) {
    if ((a.landmarks[i].base - c.landmarks[i].base).norm() > 0.5) ++moved;
  }
  EXPECT_GT(moved, static_cast<int>(a.landmarks.size()) / 2);
}

TEST(SimScene, LandmarksAreNumberedAlongTheStreetAndStandOnTheGround) {
  const SimScene scene = GenerateScene(SceneOptions{}, 1);
  const SceneOptions defaults;
  const int poles_requested = defaults.poles.lamp_posts + defaults.poles.sign_posts +
                              defaults.poles.traffic_lights + defaults.poles.utility_poles;
  std::map<std::string, int> per_class;
  std::set<std::string> subtypes;
  for (std::size_t i = 0; i < scene.landmarks.size(); ++i) {
    const SimLandmark& l = scene.landmarks[i];
    EXPECT_EQ(l.id, static_cast<int>(i) + 1);
    if (i > 0) {
      EXPECT_GE(l.s, scene.landmarks[i - 1].s);
    }
    ++per_class[l.class_name];
    subtypes.insert(l.subtype);
    ASSERT_FALSE(l.parts.empty());
    // The main axis (first part: shaft or trunk) is a vertical cylinder through the base.
    const Shape& axis = scene.shapes[static_cast<std::size_t>(l.parts.front().shape)];
    ASSERT_EQ(axis.type, ShapeType::kCylinder);
    EXPECT_NEAR((axis.p0 - l.base).head<2>().norm(), 0.0, 1e-9);
    EXPECT_NEAR(2 * axis.extent.x(), l.diameter, 1e-12);
    // The base is on the ground: a ray straight down from above the base lands on it.
    Ray down;
    down.origin = l.base + Eigen::Vector3d(0.5 * l.diameter + 0.02, 0, 100);
    down.direction = -Eigen::Vector3d::UnitZ();
    double ground = kNoHit;
    for (const auto& s : scene.shapes) {
      if (s.type == ShapeType::kTriangle) ground = std::min(ground, IntersectShape(s, down, 0, 1000));
    }
    EXPECT_NEAR(100 - ground, 0.0, 0.02) << "landmark " << l.id;  // sidewalk slope over 2 cm
    EXPECT_GT(l.height, 1.5);
    // Every part carries the landmark id; its surfaces have pole/sign or trunk/vegetation classes.
    for (const auto& part : l.parts) {
      const Surface& s = scene.SurfaceOf(part.shape);
      EXPECT_EQ(s.landmark, l.id);
      if (l.class_name == "pole") {
        EXPECT_TRUE(s.semantic == semantic::kPole || s.semantic == semantic::kTrafficSign);
      } else {
        EXPECT_TRUE(s.semantic == semantic::kTrunk || s.semantic == semantic::kVegetation);
      }
    }
  }
  EXPECT_GE(per_class["pole"], poles_requested * 8 / 10);
  EXPECT_GE(per_class["tree"], defaults.trees.count * 8 / 10);
  for (const char* kind : {"lamp_post", "sign_post", "traffic_light", "utility_pole", "broadleaf"}) {
    EXPECT_TRUE(subtypes.count(kind)) << kind;
  }
  // Some crowns touch each other (rows), and some poles stand under a crown.
  int touching = 0;
  for (const auto& a : scene.landmarks) {
    for (const auto& b : scene.landmarks) {
      if (a.id >= b.id || (a.class_name != "tree" && b.class_name != "tree")) continue;
      for (const auto& pa : a.parts) {
        if (pa.role != "crown" && b.class_name == "tree" && a.class_name == "tree") continue;
        for (const auto& pb : b.parts) {
          Eigen::Vector3d lo_a, hi_a, lo_b, hi_b;
          ShapeBounds(scene.shapes[static_cast<std::size_t>(pa.shape)], lo_a, hi_a);
          ShapeBounds(scene.shapes[static_cast<std::size_t>(pb.shape)], lo_b, hi_b);
          if ((lo_a.array() <= hi_b.array()).all() && (lo_b.array() <= hi_a.array()).all()) ++touching;
        }
      }
    }
  }
  EXPECT_GT(touching, 5);
}

TEST(SimScene, LandmarkDistanceIsZeroOnItsSurface) {
  const SimScene scene = GenerateScene(SmallScene(), 2);
  ASSERT_FALSE(scene.landmarks.empty());
  const SimLandmark& l = scene.landmarks.front();
  // A horizontal ray towards the shaft at 1 m height hits it; the hit is on the landmark surface.
  Ray ray;
  ray.origin = l.base + Eigen::Vector3d(-5, 0, 1.0);
  ray.direction = Eigen::Vector3d::UnitX();
  const Shape& shaft = scene.shapes[static_cast<std::size_t>(l.parts.front().shape)];
  const double t = IntersectShape(shaft, ray, 0, 10);
  ASSERT_NE(t, kNoHit);
  EXPECT_NEAR(scene.LandmarkSignedDistance(l.id, ray.origin + t * ray.direction), 0.0, 1e-9);
  EXPECT_NEAR(scene.LandmarkSignedDistance(l.id, l.base + Eigen::Vector3d(0, 0, 1.0)), -0.5 * l.diameter, 1e-9);
  EXPECT_THROW(scene.LandmarkSignedDistance(99999, l.base), std::out_of_range);
}

TEST(SimScene, TreesHaveThinRisingBranchesBelowTheCrownTop) {
  const SimScene scene = GenerateScene(SceneOptions{}, 1);
  int trees = 0;
  for (const SimLandmark& l : scene.landmarks) {
    if (l.class_name != "tree") continue;
    ++trees;
    int branches = 0;
    for (const LandmarkPart& part : l.parts) {
      if (part.role != "branch") continue;
      ++branches;
      const Shape& b = scene.shapes[static_cast<std::size_t>(part.shape)];
      ASSERT_EQ(b.type, ShapeType::kCylinder);
      EXPECT_LT(b.extent.x(), 0.5 * l.diameter);                    // thinner than the trunk
      EXPECT_LT((b.p0.head<2>() - l.base.head<2>()).norm(), 1e-9);  // leaves the trunk's axis
      EXPECT_GT(b.p0.z(), l.base.z() + 0.4);
      EXPECT_GT(b.p1.z(), b.p0.z());  // rises
      EXPECT_LT(b.p1.z(), l.base.z() + l.height);
      EXPECT_EQ(scene.SurfaceOf(part.shape).semantic, semantic::kTrunk);
    }
    EXPECT_GE(branches, 2) << "tree " << l.id;
    EXPECT_LE(branches, 5) << "tree " << l.id;
  }
  EXPECT_GT(trees, 10);
  // Switched off: no branches, and the landmarks stand where they stood.
  SceneOptions bare;
  bare.trees.low_branches = false;
  const SimScene without = GenerateScene(bare, 1);
  ASSERT_EQ(without.landmarks.size(), scene.landmarks.size());
  for (std::size_t i = 0; i < scene.landmarks.size(); ++i) {
    EXPECT_EQ(without.landmarks[i].base, scene.landmarks[i].base);
    for (const LandmarkPart& part : without.landmarks[i].parts) EXPECT_NE(part.role, "branch");
  }
}

TEST(SimScene, StakedTreesStandInALeaningTripodOrAmongUprightPostsWithBoards) {
  SceneOptions options;
  options.trees.staked_fraction = 1.0;
  const SimScene scene = GenerateScene(options, 1);
  int trees = 0, tripods = 0, uprights = 0;
  for (const SimLandmark& l : scene.landmarks) {
    if (l.class_name != "tree") continue;
    ++trees;
    const double trunk_radius = 0.5 * l.diameter;
    int leaning = 0, upright = 0, boards = 0;
    for (const LandmarkPart& part : l.parts) {
      if (part.role != "stake") continue;
      const Shape& s = scene.shapes[static_cast<std::size_t>(part.shape)];
      EXPECT_EQ(scene.SurfaceOf(part.shape).landmark, l.id);
      if (s.type == ShapeType::kBox) {
        ++boards;
        EXPECT_GT(s.p0.z(), l.base.z() + 1.0);
        EXPECT_LT(s.p0.z(), l.base.z() + 2.2);
        continue;
      }
      ASSERT_EQ(s.type, ShapeType::kCylinder);
      const double foot = (s.p0.head<2>() - l.base.head<2>()).norm();
      const double head = (s.p1.head<2>() - l.base.head<2>()).norm();
      EXPECT_LT(s.p0.z(), l.base.z());  // set into the ground
      EXPECT_GT(s.p1.z(), l.base.z() + 1.1);
      EXPECT_LT(s.p1.z(), l.base.z() + 2.3);
      EXPECT_LT(s.extent.x(), trunk_radius);  // thinner than the trunk
      if (head < foot - 0.1) {
        ++leaning;  // a tripod leg: from 0.6-1.1 m out onto the trunk's surface
        EXPECT_GE(foot, 0.55);
        EXPECT_LE(foot, 1.15);
        EXPECT_NEAR(head, trunk_radius + s.extent.x(), 0.01);
      } else {
        ++upright;  // a post 0.25-0.5 m off the trunk's surface
        EXPECT_NEAR(head, foot, 1e-9);
        EXPECT_GE(foot, trunk_radius + 0.25 - 1e-9);
        EXPECT_LE(foot, trunk_radius + 0.5 + 1e-9);
      }
    }
    EXPECT_TRUE(leaning == 0 || upright == 0) << "tree " << l.id << ": one kind of stake";
    if (leaning > 0) {
      ++tripods;
      EXPECT_GE(leaning, 3) << "tree " << l.id;
      EXPECT_LE(leaning, 4) << "tree " << l.id;
      EXPECT_EQ(boards, 0) << "tree " << l.id;
    } else {
      ++uprights;
      EXPECT_GE(upright, 2) << "tree " << l.id;
      EXPECT_LE(upright, 4) << "tree " << l.id;
      EXPECT_EQ(boards, upright == 2 ? 1 : upright) << "tree " << l.id;  // joins neighbours
    }
  }
  EXPECT_GT(trees, 10);
  EXPECT_GT(tripods, 2);
  EXPECT_GT(uprights, 2);
  // The default street has none, and stakes never move the layout.
  const SimScene bare = GenerateScene(SceneOptions{}, 1);
  ASSERT_EQ(bare.landmarks.size(), scene.landmarks.size());
  for (std::size_t i = 0; i < scene.landmarks.size(); ++i) {
    EXPECT_EQ(bare.landmarks[i].base, scene.landmarks[i].base);
    for (const LandmarkPart& part : bare.landmarks[i].parts) EXPECT_NE(part.role, "stake");
  }
}

// Leafy shapes of no landmark centred at the landmark's foot (on its base height, within reach
// of its axis).
int WeedsAtFoot(const SimScene& scene, const SimLandmark& l) {
  int n = 0;
  for (const Shape& shape : scene.shapes) {
    const Surface& surface = scene.surfaces[static_cast<std::size_t>(shape.surface)];
    if (shape.type != ShapeType::kEllipsoid || surface.landmark != 0 ||
        surface.semantic != semantic::kVegetation) {
      continue;
    }
    const double reach = (shape.p0.head<2>() - l.base.head<2>()).norm();
    n += reach <= 0.5 * l.diameter + 0.3 + 1e-9 && std::abs(shape.p0.z() - l.base.z()) < 1e-9;
  }
  return n;
}

TEST(SimScene, FootWeedsGrowAtTheChosenShareOfLandmarks) {
  SceneOptions options;
  options.clutter.foot_weeds = 1.0;
  const SimScene everywhere = GenerateScene(options, 4);
  for (const SimLandmark& l : everywhere.landmarks) {
    const int n = WeedsAtFoot(everywhere, l);
    EXPECT_GE(n, 1) << "landmark " << l.id;
    EXPECT_LE(n, 3 + 3) << "landmark " << l.id;  // its own, and a neighbour's within reach
  }
  options.clutter.foot_weeds = 0.0;
  const SimScene nowhere = GenerateScene(options, 4);
  for (const SimLandmark& l : nowhere.landmarks) EXPECT_EQ(WeedsAtFoot(nowhere, l), 0) << l.id;
  // Weeds are drawn apart from the layout: the landmarks stand where they stood.
  ASSERT_EQ(nowhere.landmarks.size(), everywhere.landmarks.size());
  for (std::size_t i = 0; i < nowhere.landmarks.size(); ++i) {
    EXPECT_EQ(nowhere.landmarks[i].base, everywhere.landmarks[i].base);
  }
  // The shipped share leaves some landmarks bare.
  const SimScene shipped = GenerateScene(SceneOptions{}, 4);
  int with = 0;
  for (const SimLandmark& l : shipped.landmarks) with += WeedsAtFoot(shipped, l) > 0;
  EXPECT_GT(with, 0);
  EXPECT_LT(with, static_cast<int>(shipped.landmarks.size()));
}

// `scene` is `bare` with shapes added after all of bare's: the same landmarks at the same
// places, bare's shapes unchanged and in order.
void ExpectPrefixWithMoreShapes(const SimScene& bare, const SimScene& scene) {
  ASSERT_EQ(bare.landmarks.size(), scene.landmarks.size());
  for (std::size_t i = 0; i < bare.landmarks.size(); ++i) {
    EXPECT_EQ(bare.landmarks[i].base, scene.landmarks[i].base);
  }
  ASSERT_GT(scene.shapes.size(), bare.shapes.size());
  for (std::size_t i = 0; i < bare.shapes.size(); ++i) {
    EXPECT_EQ(bare.shapes[i].p0, scene.shapes[i].p0) << "shape " << i;
  }
}

TEST(SimScene, PoleClutterPutsOneBinBicycleOrBushInEachPolesLowerMetre) {
  SceneOptions options;
  options.clutter.pole_clutter = 1.0;
  const SimScene scene = GenerateScene(options, 3);
  const SimScene bare = GenerateScene(SceneOptions{}, 3);
  // Clutter is drawn last and apart from the layout: the bare scene is a prefix of this one.
  ExpectPrefixWithMoreShapes(bare, scene);
  if (HasFatalFailure()) return;
  std::vector<const SimLandmark*> poles;
  for (const SimLandmark& l : scene.landmarks) {
    if (l.class_name == "pole") poles.push_back(&l);
  }
  ASSERT_GT(poles.size(), 20u);
  // Each added shape belongs to no landmark and stands in a pole's lower 1.35 m, within 1.4 m of
  // its axis; per surface: a bin (one wide cylinder), a bush (one leafy ellipsoid) or a bicycle
  // (frame: 8 thin tubes; tyres: 24 short ones).
  std::map<int, std::vector<const Shape*>> by_surface;
  for (std::size_t i = bare.shapes.size(); i < scene.shapes.size(); ++i) {
    const Shape& shape = scene.shapes[i];
    EXPECT_EQ(scene.SurfaceOf(static_cast<int>(i)).landmark, 0);
    const Eigen::Vector3d& at = shape.p0;
    double nearest = 1e9, base_z = 0.0;
    for (const SimLandmark* pole : poles) {
      const double d = (at.head<2>() - pole->base.head<2>()).norm();
      if (d < nearest) nearest = d, base_z = pole->base.z();
    }
    EXPECT_LT(nearest, 1.4) << "shape " << i;
    const bool round = shape.type == ShapeType::kEllipsoid;
    const double top = round ? at.z() + shape.extent.z() : std::max(shape.p0.z(), shape.p1.z());
    const double bottom = round ? at.z() - shape.extent.z() : std::min(shape.p0.z(), shape.p1.z());
    EXPECT_LT(top, base_z + 1.35) << "shape " << i;
    EXPECT_GT(bottom, base_z - 0.1) << "shape " << i;
    by_surface[shape.surface].push_back(&shape);
  }
  int bins = 0, bushes = 0, frames = 0, tyres = 0;
  for (const auto& [surface, shapes] : by_surface) {
    const Shape& first = *shapes.front();
    if (first.type == ShapeType::kEllipsoid) {
      ++bushes;
      EXPECT_EQ(scene.surfaces[static_cast<std::size_t>(surface)].semantic, semantic::kVegetation);
    } else if (shapes.size() == 1) {
      ++bins;
      EXPECT_GE(first.extent.x(), 0.15 - 1e-9);
    } else if (shapes.size() == 8) {
      ++frames;
    } else {
      ++tyres;
      EXPECT_EQ(shapes.size(), 24u);
    }
  }
  EXPECT_EQ(frames, tyres);
  EXPECT_EQ(bins + bushes + frames, static_cast<int>(poles.size()));
  EXPECT_GT(bins, 3);
  EXPECT_GT(bushes, 3);
  EXPECT_GT(frames, 3);
}

// Street coordinates (s, d) of a point: the nearest of centreline samples every 5 cm.
Eigen::Vector2d StreetCoordinates(const StreetGeometry& street, const Eigen::Vector2d& xy) {
  double best = 1e9, best_s = 0.0;
  for (double s = 0.0; s <= street.length(); s += 0.05) {
    const double d = (xy - street.Centre(s)).norm();
    if (d < best) best = d, best_s = s;
  }
  return {best_s, (xy - street.Centre(best_s)).dot(street.Left(best_s))};
}

TEST(SimScene, PedestriansStandOnTheSidewalksAndMoveNothingElse) {
  SceneOptions options;
  options.clutter.pedestrians = 12;
  const SimScene scene = GenerateScene(options, 5);
  const SimScene bare = GenerateScene(SceneOptions{}, 5);
  // People are drawn last and apart from the layout: the scene without them is a prefix.
  ExpectPrefixWithMoreShapes(bare, scene);
  if (HasFatalFailure()) return;
  // Each person: two legs, a torso, two arms, a head (an ellipsoid of its own surface), maybe a
  // bag; all of class person, of no landmark, on the sidewalk and at most 1.95 m tall.
  const StreetGeometry& street = scene.street;
  std::map<int, int> shapes_of_surface;
  for (std::size_t i = bare.shapes.size(); i < scene.shapes.size(); ++i) {
    ++shapes_of_surface[scene.shapes[i].surface];
  }
  int heads = 0;
  for (std::size_t i = bare.shapes.size(); i < scene.shapes.size(); ++i) {
    const Shape& shape = scene.shapes[i];
    const Surface& surface = scene.SurfaceOf(static_cast<int>(i));
    EXPECT_EQ(surface.landmark, 0);
    EXPECT_EQ(surface.semantic, semantic::kPerson);
    const Eigen::Vector2d sd = StreetCoordinates(street, shape.p0.head<2>());
    EXPECT_GT(std::abs(sd.y()), street.road_half_width() + 0.2) << "shape " << i;
    EXPECT_LT(std::abs(sd.y()), street.sidewalk_outer()) << "shape " << i;
    // Ellipsoids and boxes: centre p0, half extents along the rotated axes; cylinders: p0 to p1.
    const bool round = shape.type == ShapeType::kEllipsoid;
    const bool centred = round || shape.type == ShapeType::kBox;
    const double reach_z = shape.rotation.row(2).cwiseAbs().dot(shape.extent);
    const double top = centred ? shape.p0.z() + reach_z : std::max(shape.p0.z(), shape.p1.z());
    const double bottom = centred ? shape.p0.z() - reach_z : std::min(shape.p0.z(), shape.p1.z());
    const double ground = street.Point(sd.x(), sd.y()).z();
    EXPECT_LT(top, ground + 1.95 + 0.05) << "shape " << i;
    EXPECT_GT(bottom, ground - 0.05) << "shape " << i;
    if (round && shapes_of_surface[shape.surface] == 1) ++heads;
  }
  EXPECT_EQ(heads, 12);
  const std::size_t added = scene.shapes.size() - bare.shapes.size();
  EXPECT_GE(added, 6u * 12u);
  EXPECT_LE(added, 7u * 12u);
}

}  // namespace
}  // namespace landmarker::sim

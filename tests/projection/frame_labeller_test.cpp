// Known-answer tests of one-frame labelling against a ray-cast world: the exact instance image of
// the camera is the ground truth the masks must match, with and without occluders.
#include "landmarker/projection/frame_labeller.h"
#include "mini_world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

namespace landmarker {
namespace {

using test::MiniWorld;

constexpr int kPole = 1;
constexpr int kTree = 2;
constexpr int kFarPole = 3;
constexpr int kBranchyTree = 4;
constexpr int kFarTree = 5;  // a world of its own (FarTreeWithLowBranches)

struct World {
  MiniWorld world;
  PointCloud map;
  LandmarkSet landmarks;
};

Landmark MakeLandmark(int id, const std::string& cls, const Eigen::Vector3d& base, double height,
                      double diameter) {
  Landmark l;
  l.id = id;
  l.class_name = cls;
  l.base = base;
  l.centroid = base + Eigen::Vector3d(0, 0, 0.5 * height);
  l.height = height;
  l.diameter = diameter;
  return l;
}

// The street's LiDAR: three passes along the road, added to w.map.
void ScanStreet(World& w) {
  for (double x : {0.0, 3.0, 6.0}) {
    w.world.Scan({x, 0.3, 1.73}, -60, 60, 0.08, -24, 26, 0.25, 60.0, w.map);
  }
}

// A street: ground, a pole, a tree (trunk + crown, one instance), a far pole, scanned by a LiDAR
// from three places along the road; then optional boxes (instance 0: cars, walls), scanned on
// their own, as if they had arrived after the landmarks were mapped (the map holds the whole
// landmark and the occluder, and only the camera's depth test can tell what it sees).
World MakeWorld(const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& boxes = {}) {
  World w;
  w.world.AddGround();
  w.world.AddCylinder({12, 1.5, 0}, 0.12, 5.0, kPole);
  w.world.AddCylinder({18, -3, 0}, 0.2, 2.8, kTree);
  w.world.AddSphere({18, -3, 4.2}, 1.8, kTree);
  w.world.AddCylinder({35, 4, 0}, 0.15, 6.0, kFarPole);
  ScanStreet(w);
  MiniWorld occluders;
  for (const auto& [lo, hi] : boxes) {
    w.world.AddBox(lo, hi, 0);
    occluders.AddBox(lo, hi, 0);
  }
  for (double x : {0.0, 3.0}) occluders.Scan({x, 0.3, 1.73}, -60, 60, 0.08, -24, 26, 0.25, 60.0, w.map);
  w.landmarks.landmarks = {MakeLandmark(kPole, "pole", {12, 1.5, 0}, 5.0, 0.24),
                           MakeLandmark(kTree, "tree", {18, -3, 0}, 6.0, 3.6),
                           MakeLandmark(kFarPole, "pole", {35, 4, 0}, 6.0, 0.3)};
  return w;
}

struct Labelled {
  FrameLabels labels;
  std::vector<int> truth;
  CameraModel camera;
};

Labelled Label(const World& w, const ProjectionOptions& options,
               const Eigen::Isometry3d& cam_from_map = test::ForwardCamera({2, 0, 1.65})) {
  Labelled out;
  out.camera = test::KittiLikeCamera();
  const MapIndex index = BuildMapIndex(w.map, options);
  const LandmarkScene scene = BuildLandmarkScene(w.landmarks, w.map, index, nullptr, options);
  out.labels = LabelFrame({index, scene, out.camera, cam_from_map}, options);
  out.truth = w.world.Render(out.camera, cam_from_map);
  return out;
}

const InstanceMask* Find(const FrameLabels& labels, int id) {
  for (const auto& i : labels.instances) {
    if (i.landmark_id == id) return &i;
  }
  return nullptr;
}

double IouWithTruth(const Labelled& l, int id) {
  const InstanceMask* inst = Find(l.labels, id);
  if (!inst) return 0.0;
  return test::MaskIou(inst->FullMask(l.camera.width, l.camera.height),
                       test::InstanceOf(l.truth, l.camera.width, l.camera.height, id));
}

// True pixels of landmark `behind` that the instance of landmark `front` holds; all of them
// (and a failure) when either has no instance.
std::int64_t TruePixelsTakenBy(const Labelled& l, int behind, int front) {
  const BinaryMask truth = test::InstanceOf(l.truth, l.camera.width, l.camera.height, behind);
  const InstanceMask* b = Find(l.labels, behind);
  const InstanceMask* f = Find(l.labels, front);
  EXPECT_NE(b, nullptr) << "landmark " << behind;
  EXPECT_NE(f, nullptr) << "landmark " << front;
  if (!b || !f) return truth.Area();
  const BinaryMask mask = f->FullMask(l.camera.width, l.camera.height);
  std::int64_t n = 0;
  for (std::size_t i = 0; i < truth.pixels.size(); ++i) n += truth.pixels[i] && mask.pixels[i];
  return n;
}

double BoxIouWithTruth(const Labelled& l, int id) {
  const InstanceMask* inst = Find(l.labels, id);
  if (!inst) return 0.0;
  return test::BoxIou(inst->box, test::InstanceOf(l.truth, l.camera.width, l.camera.height, id).Box());
}

ProjectionOptions Method(const std::string& method, const std::string& shape = "concave") {
  ProjectionOptions o;
  // The mini world is scanned without range noise on a regular grid, so each point stands for
  // exactly one footprint (the default 0.35 allows for the noise of real and simulated maps).
  o.point_extent = 1.0;
  o.mask_method = method;
  o.hull_shape = shape;
  return o;
}

class EveryMethod : public ::testing::TestWithParam<std::pair<std::string, std::string>> {};

TEST_P(EveryMethod, MasksMatchTheRayCastTruth) {
  const World w = MakeWorld();
  const Labelled l = Label(w, Method(GetParam().first, GetParam().second));
  for (int id : {kPole, kTree, kFarPole}) {
    const double iou = IouWithTruth(l, id);
    // The convex hull of a tree fills the space between trunk and crown.
    const double required = (GetParam().second == "convex" && id == kTree) ? 0.7 : 0.85;
    EXPECT_GE(iou, required) << "landmark " << id;
    EXPECT_GE(BoxIouWithTruth(l, id), 0.9) << "landmark " << id;
  }
  const InstanceMask* pole = Find(l.labels, kPole);
  ASSERT_NE(pole, nullptr);
  EXPECT_GT(pole->visible_fraction, 0.9);
  EXPECT_TRUE(pole->truncated);  // its top (5 m) is above the image
  EXPECT_EQ(pole->box.y, 0);
  const InstanceMask* far_pole = Find(l.labels, kFarPole);
  ASSERT_NE(far_pole, nullptr);
  EXPECT_FALSE(far_pole->truncated);
  EXPECT_NEAR(pole->distance_m, std::hypot(10.0, 1.5), 1.5);
}

INSTANTIATE_TEST_SUITE_P(Methods, EveryMethod,
                         ::testing::Values(std::make_pair("hull", "concave"),
                                           std::make_pair("hull", "convex"),
                                           std::make_pair("points", "concave")));

TEST(LabelFrame, ConcaveHullBeatsConvexOnATree) {
  const World w = MakeWorld();
  EXPECT_GT(IouWithTruth(Label(w, Method("hull", "concave")), kTree),
            IouWithTruth(Label(w, Method("hull", "convex")), kTree) + 0.03);
}

// A 4 m pole 30 m away, one LiDAR pass: dense along each line (0.02 deg), 0.5 deg between
// lines from -5 deg up to `top_deg`.
World FarPoleInSparseLines(double top_deg) {
  World w;
  w.world.AddGround();
  w.world.AddCylinder({30, 2, 0}, 0.15, 4.0, kFarPole);
  w.world.Scan({0.0, 0.3, 1.73}, 1.5, 6.0, 0.02, -5, top_deg, 0.5, 60.0, w.map);
  w.landmarks.landmarks = {MakeLandmark(kFarPole, "pole", {30, 2, 0}, 4.0, 0.3)};
  return w;
}

TEST(LabelFrame, AFarPoleScannedInSparseLinesGetsOneMaskWithoutGaps) {
  // One LiDAR pass, dense along each scan line (0.02 deg) but 0.5 deg between lines: at 30 m
  // the lines project ~7 px apart, more than the hull's kernel (5 px, set by the point spacing,
  // which the density estimate puts between the two). The mask must not fall apart into
  // stripes (it did: mask IoU 0.3).
  const World w = FarPoleInSparseLines(5.0);
  const Labelled l = Label(w, Method("hull"));
  const InstanceMask* pole = Find(l.labels, kFarPole);
  ASSERT_NE(pole, nullptr);
  for (int y = 0; y < pole->box.h; ++y) {
    bool any = false;
    for (int x = 0; x < pole->box.w; ++x) any = any || pole->mask.at(x, y);
    EXPECT_TRUE(any) << "row " << pole->box.y + y << " of the pole's mask is empty";
  }
  // The ends lose up to half a line spacing each (nothing says how far the pole reaches).
  EXPECT_GE(IouWithTruth(l, kFarPole), 0.7);
}

TEST(LabelFrame, HullMasksReachHalfALineSpacingAboveTheTopScanLine) {
  // The far pole's top (4 m, 4.3 deg up) lies between the top line that hits it and the next
  // line up (0.5 deg, ~6 px higher), which misses it: the mask's top rises by half that gap,
  // towards the true top, and its foot stays where it was.
  const World w = FarPoleInSparseLines(6.5);
  ProjectionOptions flat = Method("hull");
  flat.top_extension = 0.0;
  ProjectionOptions raised = Method("hull");
  raised.top_extension = 0.5;
  const Labelled a = Label(w, flat), b = Label(w, raised);
  const InstanceMask* pa = Find(a.labels, kFarPole);
  const InstanceMask* pb = Find(b.labels, kFarPole);
  ASSERT_NE(pa, nullptr);
  ASSERT_NE(pb, nullptr);
  const int true_top = test::InstanceOf(a.truth, a.camera.width, a.camera.height, kFarPole).Box().y;
  EXPECT_GE(pa->box.y - pb->box.y, 2);
  EXPECT_LE(pa->box.y - pb->box.y, 4);
  EXPECT_LT(std::abs(pb->box.y - true_top), std::abs(pa->box.y - true_top));
  EXPECT_EQ(pa->box.y + pa->box.h, pb->box.y + pb->box.h);
  EXPECT_EQ(pa->box.x, pb->box.x);
  EXPECT_EQ(pa->box.w, pb->box.w);
  EXPECT_GE(IouWithTruth(b, kFarPole), IouWithTruth(a, kFarPole));
}

// Our pixels outside the true pole.
int PixelsOutsideTruth(const Labelled& l, const InstanceMask& m) {
  const BinaryMask truth = test::InstanceOf(l.truth, l.camera.width, l.camera.height, kPole);
  const BinaryMask full = m.FullMask(l.camera.width, l.camera.height);
  int n = 0;
  for (int y = 0; y < l.camera.height; ++y) {
    for (int x = 0; x < l.camera.width; ++x) n += full.at(x, y) && !truth.at(x, y) ? 1 : 0;
  }
  return n;
}

// A near pole (27 cm thick, 10 m from the camera) mapped by 12 sweeps from six places along
// the road, every return with 2 cm range noise: the outermost samples of each patch lie
// outside the true surface, as in a map accumulated from a drive.
World NoisyNearPole() {
  World w;
  w.world.AddGround();
  const Eigen::Vector3d base(12, 3, 0);
  w.world.AddCylinder(base, 0.135, 4.0, kPole);
  std::mt19937 rng(5);
  std::normal_distribution<double> range_noise(0.0, 0.02);
  for (double x : {0.0, 2.0, 4.0, 6.0, 8.0, 10.0}) {
    const Eigen::Vector3d origin(x, 0.3, 1.73);
    const double bearing = std::atan2(base.y() - origin.y(), base.x() - origin.x()) * 180.0 / M_PI;
    for (int sweep = 0; sweep < 2; ++sweep) {
      const std::size_t first = w.map.size();
      w.world.Scan(origin, bearing - 8, bearing + 8, 0.2, -6, 12, 0.4, 40.0, w.map);
      for (std::size_t i = first; i < w.map.size(); ++i) {
        const Eigen::Vector3d p = w.map.points[i].cast<double>();
        w.map.points[i] = (p + range_noise(rng) * (p - origin).normalized()).cast<float>();
      }
    }
  }
  w.landmarks.landmarks = {MakeLandmark(kPole, "pole", base, 4.0, 0.27)};
  return w;
}

TEST(LabelFrame, PullingRangeNoiseBackMakesANearPoleLessWide) {
  const World w = NoisyNearPole();
  ProjectionOptions raw;
  raw.surface_noise_radius_m = 0.0;
  raw.stem_points_margin_m = -1.0;  // the stem's silhouette would hide the noise as well
  ProjectionOptions smoothed = raw;
  smoothed.surface_noise_radius_m = 0.1;
  const Labelled a = Label(w, raw), b = Label(w, smoothed);
  const InstanceMask* pa = Find(a.labels, kPole);
  const InstanceMask* pb = Find(b.labels, kPole);
  ASSERT_NE(pa, nullptr);
  ASSERT_NE(pb, nullptr);
  // Measured: 96 -> 0 pixels outside the pole, mask IoU 0.784 -> 0.810 (its top is not seen).
  EXPECT_LT(PixelsOutsideTruth(a, *pb), PixelsOutsideTruth(a, *pa) / 2);
  EXPECT_GT(IouWithTruth(b, kPole), IouWithTruth(a, kPole) + 0.01);
}

TEST(LabelFrame, ANearStemIsDrawnByItsSilhouetteNotByItsRangeNoise) {
  const World w = NoisyNearPole();
  ProjectionOptions hulled;
  hulled.stem_points_margin_m = -1.0;
  const Labelled a = Label(w, hulled), b = Label(w, ProjectionOptions{});
  const InstanceMask* pa = Find(a.labels, kPole);
  const InstanceMask* pb = Find(b.labels, kPole);
  ASSERT_NE(pa, nullptr);
  ASSERT_NE(pb, nullptr);
  // Measured: 96 -> 0 pixels beside the pole. Its mask IoU goes 0.837 -> 0.822: the mask is
  // half a pixel per row narrower than the pole (6 mm at 10 m that the circle fitted to points
  // with 2 cm of range noise lacks), about what the noise added. On the simulated drives the
  // near stems gain (README, labelling).
  EXPECT_GT(PixelsOutsideTruth(a, *pa), 50);
  EXPECT_LT(PixelsOutsideTruth(b, *pb), PixelsOutsideTruth(a, *pa) / 4);
  EXPECT_GT(IouWithTruth(b, kPole), IouWithTruth(a, kPole) - 0.03);
  EXPECT_EQ(pb->box.y, pa->box.y);  // the pole keeps its rows
  EXPECT_EQ(pb->box.h, pa->box.h);
  // A threshold wider than the pole's silhouette leaves it to the hull again.
  ProjectionOptions narrow_only;
  narrow_only.stem_points_min_px = 1000.0;
  const Labelled c = Label(w, narrow_only);
  const InstanceMask* pc = Find(c.labels, kPole);
  ASSERT_NE(pc, nullptr);
  EXPECT_EQ(pc->area, pa->area);
}

// A far pole the LiDAR saw only from the side (it passed it on a cross street): its points
// cover the half of the camera's silhouette that faces the scanner, and the fitted stem gives
// the other half (projection.stem_silhouette).
World PoleScannedFromTheSide() {
  World w;
  w.world.AddGround();
  const Eigen::Vector3d base(30, 0, 0);
  w.world.AddCylinder(base, 0.15, 4.0, kFarPole);
  for (double x : {26.0, 30.0, 34.0}) w.world.Scan({x, 9.0, 1.73}, -130, -50, 0.1, -20, 10, 0.2, 40.0, w.map);
  w.landmarks.landmarks = {MakeLandmark(kFarPole, "pole", base, 4.0, 0.3)};
  return w;
}

TEST(LabelFrame, APoleSeenFromTheSideGetsItsWholeSilhouette) {
  const World w = PoleScannedFromTheSide();
  ProjectionOptions without = Method("hull");
  without.stem_silhouette = false;
  const Labelled a = Label(w, without), b = Label(w, Method("hull"));
  const BinaryMask truth = test::InstanceOf(b.truth, b.camera.width, b.camera.height, kFarPole);
  ASSERT_GT(truth.Area(), 100);
  const InstanceMask* half = Find(a.labels, kFarPole);
  const InstanceMask* whole = Find(b.labels, kFarPole);
  ASSERT_NE(half, nullptr);
  ASSERT_NE(whole, nullptr);
  // Measured: mask IoU 0.54 -> 0.87, box IoU 0.55 -> 0.87.
  EXPECT_LT(IouWithTruth(a, kFarPole), 0.7);
  EXPECT_GT(IouWithTruth(b, kFarPole), 0.85);
  EXPECT_GT(BoxIouWithTruth(b, kFarPole), 0.85);
}

TEST(LabelFrame, AHiddenLandmarkGetsNoAnnotation) {
  // A wall between the camera and the pole, wider and taller than the pole's silhouette.
  const World w = MakeWorld({{{7.0, 0.2, 0.0}, {7.3, 2.0, 4.5}}});
  for (const char* method : {"hull", "points"}) {
    const Labelled l = Label(w, Method(method));
    EXPECT_EQ(test::InstanceOf(l.truth, l.camera.width, l.camera.height, kPole).Area(), 0);
    EXPECT_EQ(Find(l.labels, kPole), nullptr) << method;
    EXPECT_NE(Find(l.labels, kTree), nullptr) << method;
  }
}

TEST(LabelFrame, APartlyHiddenLandmarkGetsOnlyItsVisiblePart) {
  // A van in front of the lower half of the tree trunk and crown.
  const World w = MakeWorld({{{13.0, -4.5, 0.0}, {15.0, -2.0, 2.6}}});
  for (const char* method : {"hull", "points"}) {
    const Labelled l = Label(w, Method(method));
    const InstanceMask* tree = Find(l.labels, kTree);
    ASSERT_NE(tree, nullptr) << method;
    EXPECT_LT(tree->visible_fraction, 0.95) << method;
    EXPECT_GE(IouWithTruth(l, kTree), 0.85) << method;
    // No tree pixel where the truth shows the van.
    const BinaryMask full = tree->FullMask(l.camera.width, l.camera.height);
    const BinaryMask van = test::InstanceOf(l.truth, l.camera.width, l.camera.height, 0);
    std::int64_t on_van = 0;
    for (std::size_t i = 0; i < full.pixels.size(); ++i) on_van += full.pixels[i] && van.pixels[i];
    EXPECT_LT(on_van, tree->area / 20) << method;
  }
}

TEST(LabelFrame, WhereTwoLandmarksOverlapTheNearerOneGetsThePixels) {
  // A second pole just in front of the tree's trunk on the camera's line of sight, nearer than
  // the occlusion tolerance (so the depth buffer does not cut the trunk's mask): its pixels
  // are its own, the tree's mask goes around it, and no pixel is in two instances.
  constexpr int kNearPole = 5;
  const World without = MakeWorld();
  World w = without;
  const Eigen::Vector3d at(17.56, -2.92, 0.0);  // 0.45 m before the trunk's axis
  w.world.AddCylinder(at, 0.1, 4.0, kNearPole);
  w.map = PointCloud();
  ScanStreet(w);
  w.landmarks.landmarks.push_back(MakeLandmark(kNearPole, "pole", at, 4.0, 0.2));
  const Labelled l = Label(w, Method("hull"));
  const InstanceMask* pole = Find(l.labels, kNearPole);
  const InstanceMask* tree = Find(l.labels, kTree);
  ASSERT_NE(pole, nullptr);
  ASSERT_NE(tree, nullptr);
  const int W = l.camera.width, H = l.camera.height;
  const BinaryMask tree_truth = test::InstanceOf(l.truth, W, H, kTree);
  // The pole does hide part of the tree's true outline.
  const BinaryMask tree_alone =
      test::InstanceOf(without.world.Render(l.camera, test::ForwardCamera({2, 0, 1.65})), W, H, kTree);
  ASSERT_GT(tree_alone.Area(), tree_truth.Area() + 50);
  EXPECT_GE(IouWithTruth(l, kNearPole), 0.8);
  EXPECT_GE(IouWithTruth(l, kTree), 0.8);
  std::vector<int> owners(static_cast<std::size_t>(W) * H, 0);
  for (const InstanceMask& inst : l.labels.instances) {
    const BinaryMask full = inst.FullMask(W, H);
    for (std::size_t i = 0; i < full.pixels.size(); ++i) owners[i] += full.pixels[i];
  }
  EXPECT_EQ(*std::max_element(owners.begin(), owners.end()), 1);
}

TEST(LabelFrame, ANearerLandmarksSplatsDoNotCutTheEdgeOffTheOneBehind) {
  // A thin pole far in front of the far pole's left half (15 m nearer: beyond the occlusion
  // tolerance). The depth buffer's splats of the near pole reach past its outline, which its
  // mask does not: beside it the far pole is what the camera sees, and the pixels there stay
  // the far pole's instead of going to neither.
  constexpr int kNearPole = 5;
  World w = MakeWorld();
  const Eigen::Vector3d at(20.0, 2.18 + 0.12, 0.0);
  w.world.AddCylinder(at, 0.08, 4.0, kNearPole);
  w.map = PointCloud();
  ScanStreet(w);
  w.landmarks.landmarks.push_back(MakeLandmark(kNearPole, "pole", at, 4.0, 0.16));
  ProjectionOptions o = Method("hull");
  o.splat_scale = 3.0;  // splats well beyond the outline (hole filling between sparse points)
  const Labelled l = Label(w, o);
  const int W = l.camera.width, H = l.camera.height;
  const BinaryMask far_truth = test::InstanceOf(l.truth, W, H, kFarPole);
  const BinaryMask near_truth = test::InstanceOf(l.truth, W, H, kNearPole);
  ASSERT_GT(far_truth.Area(), 200);
  ASSERT_GT(near_truth.Area(), 200);
  const InstanceMask* far = Find(l.labels, kFarPole);
  const InstanceMask* near = Find(l.labels, kNearPole);
  ASSERT_NE(far, nullptr);
  ASSERT_NE(near, nullptr);
  // True far-pole pixels that no instance of ours holds.
  const BinaryMask far_mask = far->FullMask(W, H), near_mask = near->FullMask(W, H);
  std::int64_t lost = 0;
  for (std::size_t i = 0; i < far_truth.pixels.size(); ++i) {
    lost += far_truth.pixels[i] && !far_mask.pixels[i] && !near_mask.pixels[i];
  }
  EXPECT_LT(lost, far_truth.Area() / 20) << lost << " of " << far_truth.Area();
  EXPECT_GE(IouWithTruth(l, kFarPole), 0.8);
  EXPECT_GE(IouWithTruth(l, kNearPole), 0.8);
}

TEST(LabelFrame, WhereANearerMaskOnlyFillsAGapTheLandmarkSeenThroughItKeepsThePixels) {
  // A near landmark of two legs and a bar on top (a sign gantry), 15 m in front of the far
  // pole, which the camera sees between the legs. The near landmark's concave hull fills the
  // gap between its legs, but no point of it is there and the map shows the far pole: those
  // pixels are the far pole's.
  constexpr int kGantry = 5;
  World w = MakeWorld();
  const Eigen::Vector3d at(20.0, 2.18, 0.0);
  for (double dy : {-0.18, 0.18}) {
    w.world.AddCylinder(at + Eigen::Vector3d(0, dy, 0), 0.04, 3.0, kGantry);
  }
  w.world.AddCapsule(at + Eigen::Vector3d(0, -0.18, 3.0), at + Eigen::Vector3d(0, 0.18, 3.0), 0.05,
                     kGantry);
  w.map = PointCloud();
  ScanStreet(w);
  w.landmarks.landmarks.push_back(MakeLandmark(kGantry, "pole", at, 3.05, 0.44));
  const Labelled l = Label(w, Method("hull"));
  ASSERT_GT(test::InstanceOf(l.truth, l.camera.width, l.camera.height, kFarPole).Area(), 200);
  const std::int64_t taken = TruePixelsTakenBy(l, kFarPole, kGantry);
  // Measured: 33 of the far pole's 896 true pixels in the gantry's mask when the nearer mask
  // took every pixel it covered, 7 now (IoU 0.949 -> 0.970).
  EXPECT_LT(taken, 16);
  EXPECT_GE(IouWithTruth(l, kFarPole), 0.95);
  EXPECT_GE(IouWithTruth(l, kGantry), 0.85);
}

TEST(LabelFrame, BesideANearerLandmarksThinBranchTheOneSeenThroughKeepsThePixelsItsPointsFallIn) {
  // A thin tilted branch (4 cm thick) 18 m in front of a thick far trunk. The branch's
  // splats, wide here, reach a few pixels past it, over pixels where the camera sees the
  // trunk. Where none of the branch's points falls in such a pixel and one of the trunk's
  // does, the trunk keeps it, though the branch's mask holds it.
  constexpr int kBranch = 5, kFarTrunk = 6;
  World w = MakeWorld();
  const Eigen::Vector3d trunk(38.0, 8.0, 0.0), at(20.0, 4.0, 0.0);
  w.world.AddCylinder(trunk, 0.35, 6.0, kFarTrunk);
  w.world.AddCapsule(at + Eigen::Vector3d(0, -0.8, 2.0), at + Eigen::Vector3d(0, 0.8, 3.2), 0.02,
                     kBranch);
  w.map = PointCloud();
  // Ten scans along the road (only the sector of the two), as in an accumulated map.
  for (int k = 0; k < 10; ++k) {
    w.world.Scan({0.8 * k, 0.3, 1.73}, 0, 25, 0.08, -12, 16, 0.25, 60.0, w.map);
  }
  w.landmarks.landmarks.push_back(MakeLandmark(kFarTrunk, "tree", trunk, 6.0, 0.7));
  w.landmarks.landmarks.push_back(
      MakeLandmark(kBranch, "tree", at + Eigen::Vector3d(0, 0, 2.0), 1.2, 1.6));
  ProjectionOptions o = Method("hull");
  o.splat_scale = 3.0;  // splats well beyond the branch's outline
  const Labelled l = Label(w, o);
  ASSERT_GT(test::InstanceOf(l.truth, l.camera.width, l.camera.height, kFarTrunk).Area(), 1000);
  const std::int64_t taken = TruePixelsTakenBy(l, kFarTrunk, kBranch);
  // Measured: 17 of the trunk's 1673 true pixels in the branch's mask without the rule (the
  // branch's IoU 0.535), 8 with it (0.555).
  EXPECT_LT(taken, 12);
  EXPECT_GE(IouWithTruth(l, kFarTrunk), 0.9);
  EXPECT_GE(IouWithTruth(l, kBranch), 0.55);
}

// A bare tree far down the street whose low branches leave its trunk on one side, scanned from
// ten places along the road (scan lines interleave as in an accumulated map). Points on two
// branches in one pixel column are a branch spacing apart (about 9 px), three times the lines'.
World FarTreeWithLowBranches() {
  World w;
  w.world.AddGround();
  const Eigen::Vector3d base(55, 3, 0);
  w.world.AddCylinder(base, 0.2, 4.0, kFarTree);
  for (double z : {1.0, 1.7, 2.4, 3.1}) {
    w.world.AddCapsule(base + Eigen::Vector3d(0, 0.15, z), base + Eigen::Vector3d(0, 1.3, z + 0.4),
                       0.05, kFarTree);
  }
  for (int k = 0; k < 10; ++k) {
    w.world.Scan({0.8 * k, 0.3, 1.73}, 0, 7, 0.08, -5, 10, 0.25, 90.0, w.map);
  }
  w.landmarks.landmarks = {MakeLandmark(kFarTree, "tree", base, 4.0, 2.6)};
  return w;
}

TEST(LabelFrame, GapsFromOneBranchToTheNextDoNotWidenTheTrunk) {
  // Column closing bridged the 0.9 quantile of the gaps, here the gap from one branch to the
  // next: the columns beside the trunk under each branch filled, 2-3 px wide (73 pixels more
  // than a pixel beside the truth in their row, mask IoU 0.66). At the outline's edge it bridges
  // at most two line spacings now (21 such pixels, where the branches join the trunk; IoU 0.74).
  const World w = FarTreeWithLowBranches();
  const Labelled l = Label(w, Method("hull"));
  const InstanceMask* tree = Find(l.labels, kFarTree);
  ASSERT_NE(tree, nullptr);
  const int W = l.camera.width, H = l.camera.height;
  const BinaryMask truth = test::InstanceOf(l.truth, W, H, kFarTree);
  const BinaryMask mask = tree->FullMask(W, H);
  int wide = 0;  // mask pixels more than 1 px from the truth in their row
  for (int y = 0; y < H; ++y) {
    for (int x = 0; x < W; ++x) {
      if (!mask.at(x, y)) continue;
      bool near = false;
      for (int dx = -1; dx <= 1; ++dx) near = near || (x + dx >= 0 && x + dx < W && truth.at(x + dx, y));
      if (!near) ++wide;
    }
  }
  EXPECT_LT(wide, 36);
  EXPECT_GE(IouWithTruth(l, kFarTree), 0.7);
}

TEST(LabelFrame, ALandmarkAtTheBorderIsTruncated) {
  const World w = MakeWorld();
  // Turn right until the pole (8.5 deg left of the road from the camera) sits on the left image
  // border, which is 40.2 deg off the optical axis.
  const double yaw = -(40.2 - 8.5) * M_PI / 180.0;
  const Labelled l = Label(w, Method("hull"), test::ForwardCamera({2, 0, 1.65}, yaw));
  const InstanceMask* pole = Find(l.labels, kPole);
  ASSERT_NE(pole, nullptr);
  const BinaryMask truth = test::InstanceOf(l.truth, l.camera.width, l.camera.height, kPole);
  ASSERT_GT(truth.Area(), 0);
  EXPECT_TRUE(pole->truncated);
  EXPECT_TRUE(pole->box.x == 0 || pole->box.x + pole->box.w == l.camera.width);
  EXPECT_GE(IouWithTruth(l, kPole), 0.8);
}

TEST(LabelFrame, CylinderRuleFindsTheSameLandmarks) {
  World w = MakeWorld();
  w.map.label.clear();  // no labels: the cylinder rule takes over
  ProjectionOptions o = Method("hull");
  const MapIndex index = BuildMapIndex(w.map, o);
  const LandmarkScene scene = BuildLandmarkScene(w.landmarks, w.map, index, nullptr, o);
  EXPECT_EQ(scene.source, "cylinder");
  const Labelled l = Label(w, o);
  for (int id : {kPole, kTree, kFarPole}) EXPECT_GE(IouWithTruth(l, id), 0.8) << id;
}

TEST(LabelFrame, NothingBehindTheCamera) {
  const World w = MakeWorld();
  // Looking backwards along the road: every landmark is behind.
  const Labelled l = Label(w, Method("hull"), test::ForwardCamera({2, 0, 1.65}, M_PI));
  EXPECT_TRUE(l.labels.instances.empty());
}

// A tree with two thin branches (r 2.5 cm) rising 35 deg off vertical from its trunk (r 0.2 m),
// broadside to the camera 12 m away: the far one (from the road) reaches into the crown, the
// near one ends in the open. The LiDAR hits the branches on every scan line that crosses them,
// so the hull of all the tree's points closes the wedge between far branch, trunk and crown,
// and the hole filling fills it, though the camera sees the background there.
const Eigen::Vector3d kBranchyBase(14, -2, 0);
constexpr double kBranchTilt = 35.0 * M_PI / 180.0;

// The point `s` metres along a branch's axis; the far branch leaves the trunk's axis at 1.4 m
// towards map -y, the near one at 1.2 m towards +y.
Eigen::Vector3d OnBranch(bool far, double s) {
  const double side = far ? -1.0 : 1.0, z0 = far ? 1.4 : 1.2;
  return kBranchyBase +
         Eigen::Vector3d(0, side * s * std::sin(kBranchTilt), z0 + s * std::cos(kBranchTilt));
}

World MakeBranchyTree(double elevation_step_deg = 0.25) {
  World w;
  w.world.AddGround();
  w.world.AddCylinder(kBranchyBase, 0.2, 3.0, kBranchyTree);
  w.world.AddSphere(kBranchyBase + Eigen::Vector3d(0, 0, 4.2), 1.5, kBranchyTree);
  for (const bool far : {true, false}) {
    w.world.AddCapsule(OnBranch(far, 0.0), OnBranch(far, 2.2), 0.025, kBranchyTree);
  }
  // Half the street's azimuth density and only towards the tree: the thin-part search spends
  // its time on the crown's neighbourhoods.
  for (double x : {0.0, 3.0, 6.0}) {
    w.world.Scan({x, 0.3, 1.73}, -40, 20, 0.16, -24, 26, elevation_step_deg, 60.0, w.map);
  }
  w.landmarks.landmarks = {MakeLandmark(kBranchyTree, "tree", kBranchyBase, 5.7, 3.0)};
  return w;
}

// One frame of the street camera labelled with thin parts (the defaults) and without (radius
// 0), from one map index.
struct ThinComparison {
  Labelled with, without;
  std::int64_t thin_points = 0;  // over all landmarks, with thin parts
};

ThinComparison CompareThinParts(const World& w) {
  const Eigen::Isometry3d cam_from_map = test::ForwardCamera({2, 0, 1.65});
  ThinComparison c;
  // The trunk is hulled with the rest (as in a far view): the stem's silhouette would take
  // over the trunk's points, and with them the wedges these tests are about.
  ProjectionOptions with = Method("hull");
  with.stem_points_margin_m = -1.0;
  ProjectionOptions without = with;
  without.thin_part_radius_m = 0.0;
  const MapIndex index = BuildMapIndex(w.map, with);
  for (const bool thin : {true, false}) {
    const ProjectionOptions& o = thin ? with : without;
    Labelled& l = thin ? c.with : c.without;
    const LandmarkScene scene = BuildLandmarkScene(w.landmarks, w.map, index, nullptr, o);
    for (const auto& cloud : scene.clouds) {
      if (thin) c.thin_points += std::count(cloud.thin.thin.begin(), cloud.thin.thin.end(), 1);
    }
    l.camera = test::KittiLikeCamera();
    l.labels = LabelFrame({index, scene, l.camera, cam_from_map}, o);
  }
  c.with.truth = w.world.Render(c.with.camera, cam_from_map);
  c.without.truth = c.with.truth;
  return c;
}

// The pixel nearest to where a map point projects in the street camera; (-1, -1) behind it.
Eigen::Vector2i PixelOf(const Labelled& l, const Eigen::Vector3d& point) {
  const auto uv = l.camera.Project(test::ForwardCamera({2, 0, 1.65}) * point);
  if (!uv) return {-1, -1};
  return {static_cast<int>(std::lround(uv->x())), static_cast<int>(std::lround(uv->y()))};
}

int TruthAt(const Labelled& l, const Eigen::Vector2i& q) {
  EXPECT_TRUE(q.x() >= 0 && q.y() >= 0 && q.x() < l.camera.width && q.y() < l.camera.height);
  return l.truth[static_cast<std::size_t>(q.y()) * l.camera.width + q.x()];
}

TEST(LabelFrame, ThinBranchesAreDrawnAsLinesAndTheWedgeBesideThemStaysOpen) {
  const ThinComparison c = CompareThinParts(MakeBranchyTree());
  ASSERT_GT(c.thin_points, 100) << "the branches were not found";
  const double iou_with = IouWithTruth(c.with, kBranchyTree);
  const double iou_without = IouWithTruth(c.without, kBranchyTree);
  EXPECT_GE(iou_with, 0.9);
  EXPECT_GT(iou_with, iou_without + 0.03);

  const InstanceMask* with = Find(c.with.labels, kBranchyTree);
  const InstanceMask* without = Find(c.without.labels, kBranchyTree);
  ASSERT_NE(with, nullptr);
  ASSERT_NE(without, nullptr);
  const int W = c.with.camera.width, H = c.with.camera.height;
  const BinaryMask with_mask = with->FullMask(W, H), without_mask = without->FullMask(W, H);

  // Halfway between trunk and far branch, below the crown: 15 px from each in the image.
  const Eigen::Vector2i wedge = PixelOf(c.with, kBranchyBase + Eigen::Vector3d(0, -0.45, 2.4));
  ASSERT_EQ(TruthAt(c.with, wedge), 0);
  EXPECT_TRUE(without_mask.at(wedge.x(), wedge.y()));
  EXPECT_FALSE(with_mask.at(wedge.x(), wedge.y()));

  // The branches themselves stay in the mask (points on their axes, clear of trunk and crown).
  for (const bool far : {true, false}) {
    for (double s : {0.6, 1.0, 1.4}) {
      const Eigen::Vector2i q = PixelOf(c.with, OnBranch(far, s));
      ASSERT_EQ(TruthAt(c.with, q), kBranchyTree);
      EXPECT_TRUE(with_mask.at(q.x(), q.y())) << (far ? "far" : "near") << " branch at " << s;
    }
  }
}

TEST(LabelFrame, ThinBranchesHaveNoGapsBetweenSparseScanLines) {
  // Scan lines 1 deg apart cross the branches about 25 cm apart, so their points' squares
  // leave gaps along a branch: the segments between linked points must close them.
  const ThinComparison c = CompareThinParts(MakeBranchyTree(/*elevation_step_deg=*/1.0));
  const InstanceMask* tree = Find(c.with.labels, kBranchyTree);
  ASSERT_NE(tree, nullptr);
  const BinaryMask mask = tree->FullMask(c.with.camera.width, c.with.camera.height);
  // Every 2 cm along the near branch's axis, from clear of the trunk to 0.4 m from its end.
  int gaps = 0;
  for (int k = 0; k <= 65; ++k) {
    const Eigen::Vector2i q = PixelOf(c.with, OnBranch(/*far=*/false, 0.5 + 0.02 * k));
    ASSERT_EQ(TruthAt(c.with, q), kBranchyTree) << "sample " << k;
    gaps += mask.at(q.x(), q.y()) ? 0 : 1;
  }
  EXPECT_EQ(gaps, 0);
  EXPECT_GT(IouWithTruth(c.with, kBranchyTree), IouWithTruth(c.without, kBranchyTree) + 0.03);
}

TEST(LabelFrame, ThinPartsChangeNothingOnAStreetWithoutBranches) {
  // Its poles, trunk and crown have no thin tilted part, so every mask stays as it was.
  const ThinComparison c = CompareThinParts(MakeWorld());
  EXPECT_EQ(c.thin_points, 0);
  ASSERT_EQ(c.with.labels.instances.size(), c.without.labels.instances.size());
  for (std::size_t i = 0; i < c.with.labels.instances.size(); ++i) {
    const InstanceMask& a = c.with.labels.instances[i];
    const InstanceMask& b = c.without.labels.instances[i];
    EXPECT_EQ(a.landmark_id, b.landmark_id);
    EXPECT_EQ(a.box.x, b.box.x);
    EXPECT_EQ(a.box.y, b.box.y);
    EXPECT_EQ(a.mask.pixels, b.mask.pixels) << "landmark " << a.landmark_id;
  }
}

}  // namespace
}  // namespace landmarker

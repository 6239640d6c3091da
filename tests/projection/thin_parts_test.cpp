// Known answers of FindThinParts on synthetic shapes: thin tilted lines are thin and linked in a
// chain along themselves; vertical lines, trunks and planes are not; a branch on a trunk is.
#include "landmarker/projection/thin_parts.h"

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace landmarker {
namespace {

using Points = std::vector<Eigen::Vector3f>;
using Link = std::pair<std::uint32_t, std::uint32_t>;

// Unit direction tilted `tilt_deg` from vertical towards +y.
Eigen::Vector3d Tilted(double tilt_deg) {
  const double t = tilt_deg * M_PI / 180.0;
  return {0.0, std::sin(t), std::cos(t)};
}

// Two unit vectors perpendicular to `axis` and to each other.
std::pair<Eigen::Vector3d, Eigen::Vector3d> Across(const Eigen::Vector3d& axis) {
  const Eigen::Vector3d e1 = axis.unitOrthogonal();
  return {e1, axis.cross(e1).normalized()};
}

// Points along start + s axis, s in [0, length], spaced uniformly in [2, 3] cm, each moved
// across the line by up to `noise` (uniform in a disc). With noise <= 1 cm two consecutive points
// are at most 3.6 cm apart and any others at least 4 cm: index order is the order along the line.
Points Line(const Eigen::Vector3d& start, const Eigen::Vector3d& axis, double length, double noise,
            std::mt19937& rng) {
  std::uniform_real_distribution<double> step(0.02, 0.03), angle(0.0, 2.0 * M_PI), unit(0.0, 1.0);
  const auto [e1, e2] = Across(axis);
  Points out;
  for (double s = 0.0; s <= length; s += step(rng)) {
    const double r = noise * std::sqrt(unit(rng)), a = angle(rng);
    out.push_back((start + s * axis + r * (std::cos(a) * e1 + std::sin(a) * e2)).cast<float>());
  }
  return out;
}

// The surface of a cylinder from `base` along `axis`: rings `spacing` apart of points `spacing`
// apart (at least 6 a ring), within `arc` radians of the ring (2 pi: all round).
Points CylinderSurface(const Eigen::Vector3d& base, const Eigen::Vector3d& axis, double radius,
                       double length, double spacing, double arc = 2.0 * M_PI) {
  const auto [e1, e2] = Across(axis);
  const int around = std::max(6, static_cast<int>(std::ceil(arc * radius / spacing)));
  Points out;
  for (double s = 0.0; s <= length; s += spacing) {
    for (int k = 0; k < around; ++k) {
      const double a = arc * k / around;
      out.push_back(
          (base + s * axis + radius * (std::cos(a) * e1 + std::sin(a) * e2)).cast<float>());
    }
  }
  return out;
}

int CountThin(const ThinParts& parts) {
  return static_cast<int>(std::count(parts.thin.begin(), parts.thin.end(), 1));
}

TEST(ThinParts, ATiltedLineIsThinAndLinkedInOneChainAlongIt) {
  std::mt19937 rng(11);
  const Points line = Line({1, 2, 0.5}, Tilted(45), 2.0, 0.01, rng);
  ASSERT_GT(line.size(), 60u);
  const ThinParts parts = FindThinParts(line);
  ASSERT_EQ(parts.thin.size(), line.size());
  EXPECT_EQ(CountThin(parts), static_cast<int>(line.size()));
  // Each point links to the next one along the line and nothing else: one chain through all.
  std::vector<Link> chain;
  for (std::uint32_t i = 0; i + 1 < line.size(); ++i) chain.emplace_back(i, i + 1);
  EXPECT_EQ(parts.links, chain);
}

TEST(ThinParts, LinksAreUniqueSortedAndSmallerIndexFirst) {
  // Two crossing lines and a shuffled order: links still come as the documented set.
  std::mt19937 rng(5);
  Points points = Line({0, 0, 1}, Tilted(50), 1.5, 0.01, rng);
  const Points other = Line({0, 1.2, 1}, Tilted(-60), 1.5, 0.01, rng);
  points.insert(points.end(), other.begin(), other.end());
  std::shuffle(points.begin(), points.end(), rng);
  const ThinParts parts = FindThinParts(points);
  ASSERT_FALSE(parts.links.empty());
  EXPECT_TRUE(std::is_sorted(parts.links.begin(), parts.links.end()));
  EXPECT_EQ(std::adjacent_find(parts.links.begin(), parts.links.end()), parts.links.end());
  for (const auto& [a, b] : parts.links) {
    EXPECT_LT(a, b);
    ASSERT_LT(b, points.size());
    EXPECT_TRUE(parts.thin[a] && parts.thin[b]);
  }
}

TEST(ThinParts, AVerticalLineIsNotThinUnlessTiltIsAllowed) {
  std::mt19937 rng(3);
  const Points line = Line({0, 0, 0}, Tilted(0), 3.0, 0.01, rng);
  const ThinParts upright = FindThinParts(line);
  EXPECT_EQ(CountThin(upright), 0);
  EXPECT_TRUE(upright.links.empty());
  ThinPartOptions any_tilt;
  any_tilt.min_tilt_deg = 0.0;
  EXPECT_EQ(CountThin(FindThinParts(line, any_tilt)), static_cast<int>(line.size()));
}

TEST(ThinParts, TiltIsJudgedAgainstMinTilt) {
  // Default min_tilt_deg = 20: a line 10 deg off vertical is a shaft, one 30 deg off a branch.
  std::mt19937 rng(4);
  const Points steep = Line({0, 0, 0}, Tilted(10), 2.0, 0.01, rng);
  const Points leaning = Line({0, 0, 0}, Tilted(30), 2.0, 0.01, rng);
  EXPECT_EQ(CountThin(FindThinParts(steep)), 0);
  EXPECT_EQ(CountThin(FindThinParts(leaning)), static_cast<int>(leaning.size()));
}

TEST(ThinParts, AThickLineIsNotThin) {
  // Spread across 7 cm (points in a disc of 14 cm radius), more than max_spread_m = 4 cm. With
  // the elongation rule off, so that the spread rule alone decides.
  std::mt19937 rng(6);
  const Points thick = Line({0, 0, 0}, Tilted(45), 2.0, 0.14, rng);
  ThinPartOptions options;
  options.min_elongation = 1.0;
  EXPECT_EQ(CountThin(FindThinParts(thick, options)), 0);
  options.max_spread_m = 0.1;
  EXPECT_EQ(CountThin(FindThinParts(thick, options)), static_cast<int>(thick.size()));
}

TEST(ThinParts, ACompactBlobIsNotThin) {
  // A ball of 5 cm radius (a knot, a tuft) spreads little across any axis but is no line.
  std::mt19937 rng(8);
  std::uniform_real_distribution<float> coord(-0.05f, 0.05f);
  Points blob;
  while (blob.size() < 300) {
    const Eigen::Vector3f p(coord(rng), coord(rng), coord(rng));
    if (p.norm() <= 0.05f) blob.push_back(p + Eigen::Vector3f(2, 3, 1));
  }
  ThinPartOptions options;
  options.min_tilt_deg = 0.0;  // its main axis points anywhere
  EXPECT_EQ(CountThin(FindThinParts(blob, options)), 0);
  options.min_elongation = 1.0;
  EXPECT_EQ(CountThin(FindThinParts(blob, options)), static_cast<int>(blob.size()));
}

TEST(ThinParts, ATrunkIsNotThin) {
  // All round (as in a map from several places) and the half one LiDAR pass sees.
  for (double arc : {2.0 * M_PI, M_PI}) {
    const Points trunk = CylinderSurface({5, 5, 0}, Eigen::Vector3d::UnitZ(), 0.2, 3.0, 0.03, arc);
    const ThinParts parts = FindThinParts(trunk);
    EXPECT_EQ(CountThin(parts), 0) << "arc " << arc;
    EXPECT_TRUE(parts.links.empty()) << "arc " << arc;
    // Nor when leaning: the trunk is too wide, whatever its tilt.
    const Points leaning = CylinderSurface({5, 5, 0}, Tilted(45), 0.2, 3.0, 0.03, arc);
    EXPECT_EQ(CountThin(FindThinParts(leaning)), 0) << "arc " << arc;
  }
}

TEST(ThinParts, APlaneIsNotThin) {
  Points wall, ground;
  for (double a = 0.0; a <= 2.0; a += 0.03) {
    for (double b = 0.0; b <= 2.0; b += 0.03) {
      wall.emplace_back(3.0f, static_cast<float>(a), static_cast<float>(b));
      ground.emplace_back(static_cast<float>(a), static_cast<float>(b), 0.0f);
    }
  }
  EXPECT_EQ(CountThin(FindThinParts(wall)), 0);
  EXPECT_EQ(CountThin(FindThinParts(ground)), 0);
}

// A trunk (r 0.2 m, 3 m) with a branch (r 2.5 cm) leaving it at 1.5 m, 40 deg from vertical,
// sampled on a grid with 2 mm of noise (so that no two neighbours are exactly equally far).
struct Tree {
  Points points;
  std::size_t trunk_points = 0;    // the first ones
  std::vector<double> from_trunk;  // per point: distance of branch points from the trunk's surface
};

Tree TreeWithBranch() {
  Tree t;
  const Eigen::Vector3d axis(0, 0, 1), base(10, -2, 0);
  t.points = CylinderSurface(base, axis, 0.2, 3.0, 0.03);
  t.trunk_points = t.points.size();
  const Eigen::Vector3d branch = Tilted(40), start = base + Eigen::Vector3d(0, 0.2, 1.5);
  const Points b = CylinderSurface(start, branch, 0.025, 1.6, 0.02);
  t.points.insert(t.points.end(), b.begin(), b.end());
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> noise(-0.002f, 0.002f);
  for (auto& p : t.points) p += Eigen::Vector3f(noise(rng), noise(rng), noise(rng));
  t.from_trunk.assign(t.points.size(), 0.0);
  for (std::size_t i = t.trunk_points; i < t.points.size(); ++i) {
    const Eigen::Vector3d p = t.points[i].cast<double>();
    t.from_trunk[i] = std::hypot(p.x() - base.x(), p.y() - base.y()) - 0.2;
  }
  return t;
}

TEST(ThinParts, ABranchOnATrunkIsThinAndTheTrunkIsNot) {
  const Tree tree = TreeWithBranch();
  const ThinPartOptions options;
  const ThinParts parts = FindThinParts(tree.points, options);
  int trunk_thin = 0, far_branch = 0, far_branch_thin = 0;
  for (std::size_t i = 0; i < tree.points.size(); ++i) {
    if (i < tree.trunk_points) {
      trunk_thin += parts.thin[i];
    } else if (tree.from_trunk[i] > options.radius_m + 0.01) {
      // Neighbourhoods that do not reach the trunk (with the noise): only branch points.
      ++far_branch;
      far_branch_thin += parts.thin[i];
    }
  }
  EXPECT_EQ(trunk_thin, 0);
  ASSERT_GT(far_branch, 100);
  EXPECT_EQ(far_branch_thin, far_branch);
  for (const auto& [a, b] : parts.links) {
    EXPECT_GE(a, tree.trunk_points) << "a link from the trunk";
  }
  // All thin points are one connected piece of links (union-find): the branch is not torn.
  std::vector<std::uint32_t> root(tree.points.size());
  std::iota(root.begin(), root.end(), 0u);
  const auto find = [&](std::uint32_t i) {
    while (root[i] != i) i = root[i] = root[root[i]];
    return i;
  };
  for (const auto& [a, b] : parts.links) root[find(a)] = find(b);
  std::set<std::uint32_t> pieces;
  for (std::uint32_t i = 0; i < tree.points.size(); ++i) {
    if (parts.thin[i]) pieces.insert(find(i));
  }
  EXPECT_EQ(pieces.size(), 1u);
}

TEST(ThinParts, RadiusZeroAndEmptyInputGiveNothing) {
  std::mt19937 rng(1);
  const Points line = Line({0, 0, 0}, Tilted(45), 1.0, 0.01, rng);
  ThinPartOptions off;
  off.radius_m = 0.0;
  const ThinParts none = FindThinParts(line, off);
  EXPECT_EQ(none.thin, std::vector<std::uint8_t>(line.size(), 0));
  EXPECT_TRUE(none.links.empty());
  const ThinParts empty = FindThinParts({});
  EXPECT_TRUE(empty.thin.empty());
  EXPECT_TRUE(empty.links.empty());
}

TEST(ThinParts, TooFewNeighboursAreNotThin) {
  // Points 0.5 m apart along a tilted line: each alone within radius_m = 0.3 m.
  Points sparse;
  for (int i = 0; i < 10; ++i) sparse.push_back((0.5 * i * Tilted(45)).cast<float>());
  const ThinParts isolated = FindThinParts(sparse);
  EXPECT_EQ(CountThin(isolated), 0);
  EXPECT_TRUE(isolated.links.empty());
  // Three collinear points 5 cm apart: a line, but below min_neighbours = 4 unless lowered.
  const Points three = {Eigen::Vector3f(0, 0, 0), (0.05 * Tilted(45)).cast<float>(),
                        (0.1 * Tilted(45)).cast<float>()};
  EXPECT_EQ(CountThin(FindThinParts(three)), 0);
  ThinPartOptions fewer;
  fewer.min_neighbours = 3;
  const ThinParts found = FindThinParts(three, fewer);
  EXPECT_EQ(CountThin(found), 3);
  EXPECT_EQ(found.links, (std::vector<Link>{{0, 1}, {1, 2}}));
}

TEST(ThinParts, AFarBranchHitInSparsePatchesIsThinInTheWideNeighbourhood) {
  // A branch 60 m away: each scan line crossing it leaves a compact patch (four points within
  // 2 cm), the patches 0.45 m apart along the branch. Within radius_m = 0.3 m a point sees
  // only its own patch, no line; within 1.75 x 0.3 m it sees the neighbouring patches too.
  const Eigen::Vector3d axis = Tilted(50);
  const auto [e1, e2] = Across(axis);
  Points branch;
  for (int p = 0; p < 6; ++p) {
    const Eigen::Vector3d centre = Eigen::Vector3d(1, 2, 3) + 0.45 * p * axis;
    for (const auto& [a, b] : {std::pair{-1, -1}, {1, -1}, {-1, 1}, {1, 1}}) {
      branch.push_back((centre + 0.01 * a * e1 + 0.01 * b * e2).cast<float>());
    }
  }
  ThinPartOptions narrow;
  narrow.wide_factor = 1.0;
  EXPECT_EQ(CountThin(FindThinParts(branch, narrow)), 0);
  const ThinParts wide = FindThinParts(branch);  // wide_factor 1.75 by default
  EXPECT_EQ(CountThin(wide), static_cast<int>(branch.size()));
  // The segments reach from patch to patch: every patch is linked to the next.
  for (int p = 0; p + 1 < 6; ++p) {
    const bool linked = std::any_of(wide.links.begin(), wide.links.end(), [&](const Link& l) {
      return static_cast<int>(l.first) / 4 == p && static_cast<int>(l.second) / 4 == p + 1;
    });
    EXPECT_TRUE(linked) << "patch " << p;
  }
  // A trunk judged in a wide neighbourhood is still no thin part.
  const Tree tree = TreeWithBranch();
  const Points trunk(tree.points.begin(), tree.points.begin() + static_cast<std::ptrdiff_t>(tree.trunk_points));
  ThinPartOptions wider;
  wider.wide_factor = 3.0;
  EXPECT_EQ(CountThin(FindThinParts(trunk, wider)), 0);
}

TEST(ThinParts, NeighbourhoodsHoldEveryPointWithinTheRadius) {
  // Points exactly 2.5 cm apart on a line through negative and positive coordinates: within
  // 0.29 m a point has 11 on each side, 23 with itself; only points that far from both ends
  // reach min_neighbours = 23.
  const Eigen::Vector3d start(-1.03, -0.57, -0.2);
  const Eigen::Vector3d axis = Eigen::Vector3d(0.5, 0.3, 0.8).normalized();
  Points line;
  for (int k = 0; k < 80; ++k) line.push_back((start + 0.025 * k * axis).cast<float>());
  ThinPartOptions options;
  options.radius_m = 0.29;
  options.min_neighbours = 23;
  options.wide_factor = 1.0;  // one radius (the wide one would judge the ends thin too)
  const ThinParts parts = FindThinParts(line, options);
  for (int k = 0; k < 80; ++k) {
    EXPECT_EQ(parts.thin[k], k >= 11 && k <= 68 ? 1 : 0) << "point " << k;
  }
  // In the wide neighbourhood (0.29 x 2 m: 23 on each side) the ends reach 23 neighbours too.
  options.wide_factor = 2.0;
  const ThinParts wide = FindThinParts(line, options);
  for (int k = 0; k < 80; ++k) EXPECT_EQ(wide.thin[k], 1) << "point " << k;
}

TEST(ThinParts, SameInputSameOutputWhateverThePointOrder) {
  const Tree tree = TreeWithBranch();
  const ThinParts first = FindThinParts(tree.points);
  const ThinParts again = FindThinParts(tree.points);
  EXPECT_EQ(first.thin, again.thin);
  EXPECT_EQ(first.links, again.links);
  ASSERT_GT(CountThin(first), 0);

  // shuffled[k] = points[order[k]]: the thin points and the links, mapped back, are the same
  // (the noise leaves no equally far neighbours, whose tie the order would break).
  std::vector<std::uint32_t> order(tree.points.size());
  std::iota(order.begin(), order.end(), 0u);
  std::mt19937 rng(9);
  std::shuffle(order.begin(), order.end(), rng);
  Points shuffled;
  for (std::uint32_t k : order) shuffled.push_back(tree.points[k]);
  const ThinParts other = FindThinParts(shuffled);
  std::vector<std::uint8_t> thin_back(tree.points.size(), 0);
  for (std::size_t k = 0; k < order.size(); ++k) thin_back[order[k]] = other.thin[k];
  EXPECT_EQ(thin_back, first.thin);
  std::vector<Link> links_back;
  for (const auto& [a, b] : other.links) {
    links_back.emplace_back(std::min(order[a], order[b]), std::max(order[a], order[b]));
  }
  std::sort(links_back.begin(), links_back.end());
  EXPECT_EQ(links_back, first.links);
}

}  // namespace
}  // namespace landmarker

#include "landmarker/projection/stem_model.h"

#include "landmarker/features/stem_circle.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace landmarker {
namespace {

constexpr int kGaussNewtonSteps = 5;
constexpr std::size_t kMaxSlices = 400;  // stems taller than this many slices are cut off

// The centre of a circle of known radius through the points (geometric least squares, from
// `start`); `start` when the fit is ill-conditioned or wanders off by more than half a radius
// (a branch or a sign among the points).
Eigen::Vector2d RefitCentre(const std::vector<Eigen::Vector2d>& p, const Eigen::Vector2d& start,
                            double radius) {
  Eigen::Vector2d c = start;
  for (int step = 0; step < kGaussNewtonSteps; ++step) {
    Eigen::Matrix2d jtj = Eigen::Matrix2d::Zero();
    Eigen::Vector2d jtr = Eigen::Vector2d::Zero();
    for (const auto& q : p) {
      const Eigen::Vector2d d = q - c;
      const double dist = d.norm();
      if (dist < 1e-9) continue;
      const Eigen::Vector2d j = -d / dist;
      jtj += j * j.transpose();
      jtr += j * (dist - radius);
    }
    const Eigen::LDLT<Eigen::Matrix2d> ldlt(jtj);
    if (ldlt.info() != Eigen::Success || !ldlt.isPositive() ||
        jtj.determinant() < 1e-6 * jtj.trace() * jtj.trace()) {
      return start;
    }
    const Eigen::Vector2d delta = ldlt.solve(-jtr);
    if (!delta.allFinite()) return start;
    c += delta;
    if (delta.norm() < 1e-6) break;
  }
  return (c - start).norm() <= 0.5 * radius ? c : start;
}

struct Node {
  Eigen::Vector2d centre;
  float z_lo, z_hi;  // of the slice's stem points
};

// Least-squares slope of the points' xy over z (the lean of a stem whose sides are seen alike
// at every height); zero with too little spread in z.
Eigen::Vector2d LeanOf(const std::vector<Eigen::Vector3f>& band) {
  if (band.size() < 2) return Eigen::Vector2d::Zero();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : band) mean += p.cast<double>();
  mean /= static_cast<double>(band.size());
  double szz = 0.0;
  Eigen::Vector2d sxz = Eigen::Vector2d::Zero();
  for (const auto& p : band) {
    const Eigen::Vector3d d = p.cast<double>() - mean;
    szz += d.z() * d.z();
    sxz += d.head<2>() * d.z();
  }
  return szz > 1e-6 * static_cast<double>(band.size()) ? Eigen::Vector2d(sxz / szz) : Eigen::Vector2d::Zero();
}

}  // namespace

StemBand StemBandOf(const std::vector<Eigen::Vector3f>& points) {
  StemBand band;
  band.z_min = std::numeric_limits<float>::infinity();
  for (const auto& p : points) {
    if (p.allFinite()) band.z_min = std::min(band.z_min, p.z());
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3f& p = points[i];
    if (!p.allFinite()) continue;
    const double above = p.z() - band.z_min;
    if (above >= kStemBandLow && above < kStemBandHigh) band.indices.push_back(i);
  }
  return band;
}

std::vector<StemSection> FitStemModel(const std::vector<Eigen::Vector3f>& points,
                                      const StemModelOptions& o,
                                      const std::vector<Eigen::Vector3f>& origins) {
  // The breast-height circle. A leaning trunk smears its circle over the band's 1.4 m, so when
  // no circle fits upright, the band's lean is taken out and the fit tried again (leans
  // estimated from one-sided arcs are noisy: taking them out everywhere fitted worse circles on
  // the simulated drives). The centre is the axis at the band's middle.
  const StemBand band_of = StemBandOf(points);
  const float z_min = band_of.z_min;
  std::vector<Eigen::Vector3f> band;
  band.reserve(band_of.indices.size());
  for (const std::size_t i : band_of.indices) band.push_back(points[i]);
  const double breast = z_min + 0.5 * (kStemBandLow + kStemBandHigh);
  const auto acceptable = [&](const StemCircle& c) {
    return c.valid && c.arc_deg >= o.min_arc_deg && c.diameter <= o.max_diameter_m && c.rms <= o.max_rms_m;
  };
  std::vector<Eigen::Vector2d> upright;  // the band's xy with `lean` taken out (the last fit's)
  const auto fit = [&](const Eigen::Vector2d& lean) {
    upright.clear();
    for (const auto& p : band) upright.push_back(p.head<2>().cast<double>() - (p.z() - breast) * lean);
    return FitStemCircle(upright);
  };
  Eigen::Vector2d lean = Eigen::Vector2d::Zero();
  StemCircle circle = fit(lean);
  if (!acceptable(circle)) {
    lean = LeanOf(band);
    circle = fit(lean);
    if (!acceptable(circle)) return {};
  }
  if (origins.size() == points.size()) {
    // The rays move with the points when the lean is taken out (the same shift for both).
    std::vector<Eigen::Vector2d> from;
    from.reserve(band.size());
    for (std::size_t n = 0; n < band.size(); ++n) {
      const Eigen::Vector3f& origin = origins[band_of.indices[n]];
      from.push_back(origin.allFinite()
                         ? Eigen::Vector2d(origin.head<2>().cast<double>() - (band[n].z() - breast) * lean)
                         : Eigen::Vector2d::Constant(std::nan("")));
    }
    circle = RefitStemCircleAlongRays(upright, from, circle);
  }
  const double radius = 0.5 * circle.diameter;
  std::vector<std::vector<Eigen::Vector3f>> slices;
  for (const auto& p : points) {
    if (!p.allFinite()) continue;
    const auto k = static_cast<std::size_t>((p.z() - z_min) / o.slice_m);
    if (k >= kMaxSlices) continue;
    if (k >= slices.size()) slices.resize(k + 1);
    slices[k].push_back(p);
  }
  const std::size_t start =
      std::min(slices.size() - 1, static_cast<std::size_t>((breast - z_min) / o.slice_m));
  const auto middle = [&](std::size_t k) { return z_min + (static_cast<double>(k) + 0.5) * o.slice_m; };

  // One slice: its stem points around the axis predicted from the slice before (moved by the
  // lean); false when too few, or too few of the slice's points (a crown, a sign board).
  const double reach = radius + o.margin_m;
  std::map<std::size_t, Node> nodes;
  const auto follow = [&](std::size_t k, Eigen::Vector2d predicted, Eigen::Vector2d& axis) {
    std::vector<Eigen::Vector2d> stem;
    Node node{predicted, std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity()};
    for (const auto& p : slices[k]) {
      const Eigen::Vector2d xy = p.head<2>().cast<double>();
      if ((xy - predicted).norm() > reach) continue;
      stem.push_back(xy);
      node.z_lo = std::min(node.z_lo, p.z());
      node.z_hi = std::max(node.z_hi, p.z());
    }
    if (static_cast<int>(stem.size()) < o.min_slice_points ||
        (k != start && static_cast<double>(stem.size()) < o.min_stem_share * static_cast<double>(slices[k].size()))) {
      return false;
    }
    axis = RefitCentre(stem, predicted, radius);
    node.centre = axis;
    nodes[k] = node;
    return true;
  };
  const Eigen::Vector2d step = o.slice_m * lean;
  Eigen::Vector2d axis = circle.centre + (middle(start) - breast) * lean;
  for (std::size_t k = start; k < slices.size() && follow(k, axis, axis); ++k) axis += step;
  if (nodes.empty()) return {};
  axis = nodes.begin()->second.centre - step;
  for (std::size_t k = start; k-- > 0 && follow(k, axis, axis);) axis -= step;

  // Circles at the slices' middles, joined by sections; the ends reach the lowest and highest
  // stem points.
  std::vector<Eigen::Vector3f> circles;
  const auto at = [](const Node& n, double z) {
    return Eigen::Vector3f(static_cast<float>(n.centre.x()), static_cast<float>(n.centre.y()),
                           static_cast<float>(z));
  };
  const Node& lowest = nodes.begin()->second;
  const Node& highest = nodes.rbegin()->second;
  circles.push_back(at(lowest, lowest.z_lo));
  for (const auto& [k, node] : nodes) {
    circles.push_back(at(node, std::clamp<double>(middle(k), lowest.z_lo, highest.z_hi)));
  }
  circles.push_back(at(highest, highest.z_hi));
  std::vector<StemSection> sections;
  for (std::size_t i = 0; i + 1 < circles.size(); ++i) {
    if (circles[i + 1].z() <= circles[i].z()) continue;
    sections.push_back({circles[i], circles[i + 1], static_cast<float>(radius)});
  }
  return sections;
}

Eigen::Vector2f StemAxisAt(const StemSection& s, float z) {
  const float t = (z - s.bottom.z()) / (s.top.z() - s.bottom.z());
  return s.bottom.head<2>() + t * (s.top.head<2>() - s.bottom.head<2>());
}

std::optional<float> StemAxisDistance(const StemSection& s, const Eigen::Vector3f& p) {
  if (!(p.z() >= s.bottom.z() && p.z() <= s.top.z())) return std::nullopt;
  return (p.head<2>() - StemAxisAt(s, p.z())).norm();
}

std::vector<int> StemSectionOf(const std::vector<StemSection>& stem,
                               const std::vector<Eigen::Vector3f>& points, double margin_m) {
  std::vector<int> section(points.size(), -1);
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (std::size_t k = 0; k < stem.size(); ++k) {
      const auto d = StemAxisDistance(stem[k], points[i]);
      if (d && *d <= stem[k].radius + margin_m) {
        section[i] = static_cast<int>(k);
        break;
      }
    }
  }
  return section;
}

}  // namespace landmarker

#include "landmarker/features/stem_circle.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace landmarker {
namespace {

constexpr int kBandRounds = 4;
constexpr int kGaussNewtonSteps = 5;
// Circles through random point triplets tried as starts besides the algebraic fit (a branch
// or a weed among a stem's points pulls the algebraic circle off by the stem's width).
constexpr int kSampleTriplets = 256;
// Starts are scored on at most this many points (every k-th), bounding the cost on walls.
constexpr std::size_t kMaxScoredPoints = 2000;

struct Circle {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0.0;
};

// The circle through three points; false when they are (nearly) collinear.
bool Circumcircle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                  Circle& out) {
  const Eigen::Vector2d ab = b - a, ac = c - a;
  const double d = 2.0 * (ab.x() * ac.y() - ab.y() * ac.x());
  if (std::abs(d) < 1e-12) return false;
  const double ab2 = ab.squaredNorm(), ac2 = ac.squaredNorm();
  const Eigen::Vector2d offset((ac.y() * ab2 - ab.y() * ac2) / d, (ab.x() * ac2 - ac.x() * ab2) / d);
  out.centre = a + offset;
  out.radius = offset.norm();
  return std::isfinite(out.radius);
}

// Points (of every `stride`-th) within `band` of the circle.
int Support(const std::vector<Eigen::Vector2d>& p, const Circle& c, double band, std::size_t stride) {
  int n = 0;
  for (std::size_t i = 0; i < p.size(); i += stride) {
    n += std::abs((p[i] - c.centre).norm() - c.radius) < band;
  }
  return n;
}

// Algebraic circle through points p (centred): |p|^2 = 2 c.p + (r^2 - |c|^2), linear in c.
bool KasaFit(const std::vector<Eigen::Vector2d>& p, Eigen::Vector2d& centre, double& radius) {
  Eigen::MatrixXd a(static_cast<Eigen::Index>(p.size()), 3);
  Eigen::VectorXd b(static_cast<Eigen::Index>(p.size()));
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    a(r, 0) = 2.0 * p[i].x();
    a(r, 1) = 2.0 * p[i].y();
    a(r, 2) = 1.0;
    b(r) = p[i].squaredNorm();
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  qr.setThreshold(1e-10);
  if (qr.rank() < 3) return false;  // collinear or repeated points: no circle
  const Eigen::Vector3d s = qr.solve(b);
  centre = s.head<2>();
  const double r2 = s.z() + centre.squaredNorm();
  if (!std::isfinite(r2) || r2 <= 0.0) return false;
  radius = std::sqrt(r2);
  return true;
}

// Geometric refinement of (centre, radius) on the chosen points.
bool GaussNewton(const std::vector<Eigen::Vector2d>& p, const std::vector<char>& use,
                 Eigen::Vector2d& centre, double& radius) {
  for (int step = 0; step < kGaussNewtonSteps; ++step) {
    Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
    Eigen::Vector3d jtr = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!use[i]) continue;
      const Eigen::Vector2d d = p[i] - centre;
      const double dist = d.norm();
      if (dist < 1e-12) continue;
      const Eigen::Vector3d j(-d.x() / dist, -d.y() / dist, -1.0);
      jtj += j * j.transpose();
      jtr += j * (dist - radius);
    }
    const Eigen::LDLT<Eigen::Matrix3d> ldlt(jtj);
    if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) return false;
    const Eigen::Vector3d delta = ldlt.solve(-jtr);
    if (!delta.allFinite()) return false;
    centre += delta.head<2>();
    radius += delta.z();
    if (delta.norm() < 1e-7) break;
  }
  return std::isfinite(radius) && radius > 0.0;
}

}  // namespace

StemCircle FitStemCircle(const std::vector<Eigen::Vector2d>& xy, const StemCircleOptions& options) {
  StemCircle result;
  std::vector<Eigen::Vector2d> p;
  p.reserve(xy.size());
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& q : xy) {
    if (!q.allFinite()) continue;
    p.push_back(q);
    mean += q;
  }
  if (static_cast<int>(p.size()) < std::max(options.min_inliers, 3)) return result;
  mean /= static_cast<double>(p.size());
  for (auto& q : p) q -= mean;  // centred coordinates keep the algebraic fit well conditioned

  // Start: of the algebraic circle and the circles through seeded random triplets, the one
  // with the most points within the band.
  const std::size_t stride = (p.size() + kMaxScoredPoints - 1) / kMaxScoredPoints;
  const double max_radius = 0.5 * options.max_diameter_m;
  Circle best;
  int best_support = -1;
  Circle candidate;
  if (KasaFit(p, candidate.centre, candidate.radius) && candidate.radius <= max_radius) {
    best = candidate;
    best_support = Support(p, candidate, options.min_band_m, stride);
  }
  std::mt19937_64 rng(0x57e3c1dcull ^ p.size());  // the same points give the same circle
  for (int t = 0; t < kSampleTriplets; ++t) {
    const std::size_t i = rng() % p.size(), j = rng() % p.size(), k = rng() % p.size();
    if (i == j || j == k || i == k) continue;
    if (!Circumcircle(p[i], p[j], p[k], candidate) || candidate.radius > max_radius) continue;
    const int support = Support(p, candidate, options.min_band_m, stride);
    if (support > best_support) {
      best = candidate;
      best_support = support;
    }
  }
  if (best_support < 0) return result;
  Eigen::Vector2d centre = best.centre;
  double radius = best.radius;

  std::vector<char> use(p.size(), 1);
  double band = options.min_band_m;
  double sum_sq = 0.0;  // of the last round's inliers, about the refined circle
  for (int round = 0; round < kBandRounds; ++round) {
    int kept = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      use[i] = std::abs((p[i] - centre).norm() - radius) < band;
      kept += use[i];
    }
    if (kept < options.min_inliers) return result;
    if (!GaussNewton(p, use, centre, radius)) return result;
    if (radius > max_radius) return result;
    // Next band from the spread of this round's inliers.
    sum_sq = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!use[i]) continue;
      const double r = (p[i] - centre).norm() - radius;
      sum_sq += r * r;
    }
    band = std::max(options.min_band_m, options.band_sigmas * std::sqrt(sum_sq / kept));
  }

  // The arc the last round's inliers cover.
  std::vector<double> angles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!use[i]) continue;
    const Eigen::Vector2d d = p[i] - centre;
    angles.push_back(std::atan2(d.y(), d.x()));
  }
  std::sort(angles.begin(), angles.end());
  double widest_gap = angles.front() + 2.0 * M_PI - angles.back();
  for (std::size_t i = 1; i < angles.size(); ++i) widest_gap = std::max(widest_gap, angles[i] - angles[i - 1]);

  result.valid = true;
  result.centre = centre + mean;
  result.diameter = 2.0 * radius;
  result.inliers = static_cast<int>(angles.size());
  result.rms = std::sqrt(sum_sq / static_cast<double>(angles.size()));
  result.arc_deg = 360.0 - widest_gap * 180.0 / M_PI;
  return result;
}

StemCircle FitStemAtBreastHeight(const std::vector<Eigen::Vector3f>& points) {
  double z_min = std::numeric_limits<double>::infinity();
  for (const auto& p : points) {
    if (p.allFinite()) z_min = std::min(z_min, static_cast<double>(p.z()));
  }
  std::vector<Eigen::Vector2d> band;
  for (const auto& p : points) {
    if (!p.allFinite()) continue;
    const double above = p.z() - z_min;
    if (above >= kStemBandLow && above < kStemBandHigh) {
      band.push_back(p.head<2>().cast<double>());
    }
  }
  return FitStemCircle(band);
}

}  // namespace landmarker

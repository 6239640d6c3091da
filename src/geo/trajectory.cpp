#include "landmarker/geo/trajectory.h"

#include "landmarker/geo/pose.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace landmarker {
namespace {

double Ms(std::int64_t ns) {
  return static_cast<double>(ns) * 1e-6;
}

double Fraction(std::int64_t t, std::int64_t a, std::int64_t b) {
  return static_cast<double>(t - a) / static_cast<double>(b - a);
}

}  // namespace

Trajectory Trajectory::Static(const Eigen::Isometry3d& pose) {
  Trajectory t;
  t.static_ = true;
  t.samples_.push_back({0, pose});
  return t;
}

void Trajectory::Add(std::int64_t stamp_ns, const Eigen::Isometry3d& target_from_body) {
  if (static_) throw std::invalid_argument("Trajectory::Add on a static trajectory");
  if (!samples_.empty() && stamp_ns <= samples_.back().stamp_ns) {
    throw std::invalid_argument(fmt::format("Trajectory::Add: stamp {} is not after {}", stamp_ns,
                                            samples_.back().stamp_ns));
  }
  samples_.push_back({stamp_ns, target_from_body});
}

std::optional<Eigen::Isometry3d> Trajectory::PoseAt(std::int64_t t) const {
  if (static_) return samples_.front().pose;
  if (samples_.empty()) return std::nullopt;
  const auto& s = samples_;
  const std::size_t n = s.size();
  if (t < s.front().stamp_ns || t > s.back().stamp_ns) {
    const bool before = t < s.front().stamp_ns;
    const std::int64_t distance = before ? s.front().stamp_ns - t : t - s.back().stamp_ns;
    if (distance > limits_.max_extrapolation_ns) return std::nullopt;
    // Constant velocity of the end segment; a lone sample (or one across a hole) is held.
    const std::size_t i = before ? 0 : n - 2;
    if (n < 2 || s[i + 1].stamp_ns - s[i].stamp_ns > limits_.max_gap_ns) {
      return before ? s.front().pose : s.back().pose;
    }
    return InterpolatePose(s[i].pose, s[i + 1].pose, Fraction(t, s[i].stamp_ns, s[i + 1].stamp_ns));
  }
  // First sample with stamp > t; t lies in [s[hi-1], s[hi]).
  const auto it = std::upper_bound(
      s.begin(), s.end(), t, [](std::int64_t v, const PoseSample& p) { return v < p.stamp_ns; });
  const std::size_t hi = static_cast<std::size_t>(it - s.begin());
  const std::size_t lo = hi - 1;
  if (s[lo].stamp_ns == t) return s[lo].pose;
  if (s[hi].stamp_ns - s[lo].stamp_ns > limits_.max_gap_ns) return std::nullopt;
  return InterpolatePose(s[lo].pose, s[hi].pose, Fraction(t, s[lo].stamp_ns, s[hi].stamp_ns));
}

bool Trajectory::Covers(std::int64_t from, std::int64_t to) const {
  if (from > to) std::swap(from, to);
  if (!PoseAt(from) || !PoseAt(to)) return false;
  if (static_) return true;
  // Every segment that overlaps (from, to) must be short enough.
  for (std::size_t i = 0; i + 1 < samples_.size(); ++i) {
    const std::int64_t a = samples_[i].stamp_ns;
    const std::int64_t b = samples_[i + 1].stamp_ns;
    if (b <= from || a >= to) continue;
    if (b - a > limits_.max_gap_ns) return false;
  }
  return true;
}

std::string Trajectory::WhyNoPose(std::int64_t t) const {
  if (PoseAt(t)) return "";
  if (samples_.empty()) return "no pose samples";
  const auto& s = samples_;
  if (t < s.front().stamp_ns) {
    return fmt::format("{:.1f} ms before the first pose sample (max extrapolation {:.1f} ms)",
                       Ms(s.front().stamp_ns - t), Ms(limits_.max_extrapolation_ns));
  }
  if (t > s.back().stamp_ns) {
    return fmt::format("{:.1f} ms after the last pose sample (max extrapolation {:.1f} ms)",
                       Ms(t - s.back().stamp_ns), Ms(limits_.max_extrapolation_ns));
  }
  const auto it = std::upper_bound(
      s.begin(), s.end(), t, [](std::int64_t v, const PoseSample& p) { return v < p.stamp_ns; });
  const std::int64_t gap = it->stamp_ns - (it - 1)->stamp_ns;
  return fmt::format("in a {:.1f} ms gap between pose samples (max gap {:.1f} ms)", Ms(gap),
                     Ms(limits_.max_gap_ns));
}

}  // namespace landmarker

#pragma once
// A trajectory: timestamped poses of one moving frame (`target_from_body`, e.g. map_from_imu)
// and the pose at any time in between. Between neighbouring samples the pose is interpolated
// (linear translation, slerp rotation); a pair of samples further apart than `max_gap` is a hole
// and gives no pose. Before the first / after the last sample the pose is extrapolated at the
// end segment's constant velocity, but never further than `max_extrapolation`. A static
// trajectory (a rig without motion data) has one pose for all times.

#include <Eigen/Geometry>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace landmarker {

struct PoseSample {
  std::int64_t stamp_ns = 0;                               ///< time [ns]
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< target_from_body
};

/// How far a trajectory may be stretched.
struct TrajectoryLimits {
  std::int64_t max_gap_ns = 200'000'000;            ///< samples further apart: no pose between [ns]
  std::int64_t max_extrapolation_ns = 100'000'000;  ///< beyond the first/last sample [ns]
};

class Trajectory {
 public:
  Trajectory() = default;
  /// One pose for every time (a static rig).
  static Trajectory Static(const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity());

  /// Appends a sample; its stamp must be later than the last one (throws std::invalid_argument).
  void Add(std::int64_t stamp_ns, const Eigen::Isometry3d& target_from_body);
  void set_limits(const TrajectoryLimits& limits) { limits_ = limits; }
  const TrajectoryLimits& limits() const { return limits_; }

  /// The pose at `t_ns`, or nothing when t lies in a hole or too far outside the samples.
  std::optional<Eigen::Isometry3d> PoseAt(std::int64_t t_ns) const;
  /// True if PoseAt gives a pose at every time in [from_ns, to_ns].
  bool Covers(std::int64_t from_ns, std::int64_t to_ns) const;
  /// Why PoseAt(t_ns) has no pose (empty string when it has one), e.g. "123 ms after the last
  /// pose sample (max extrapolation 100 ms)".
  std::string WhyNoPose(std::int64_t t_ns) const;

  bool is_static() const { return static_; }
  bool empty() const { return !static_ && samples_.empty(); }
  const std::vector<PoseSample>& samples() const { return samples_; }

 private:
  std::vector<PoseSample> samples_;
  TrajectoryLimits limits_;
  bool static_ = false;
};

}  // namespace landmarker

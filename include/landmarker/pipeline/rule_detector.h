#pragma once
// The seed paper's rule-based pole detector on cluster geometry: tall, thin, vertical and
// standing on the ground. Its one class is "pole".

#include "landmarker/config/fields.h"
#include "landmarker/segmentation/cluster_geometry.h"

namespace landmarker {

struct RuleOptions {
  static constexpr const char* kSectionDoc =
      "the rule pole detector (detect --method rules): tall, thin, vertical, standing free on\n"
      "the ground. min_height: the paper uses 3 m on campus maps seen from many positions, but\n"
      "an HDL-64 scan sees a pole 5-25 m away only up to about 2-2.5 m (it looks at most 2 deg\n"
      "up), so 1.5 m is the default that works on single scans and maps alike; raise it to\n"
      "2.5-3 m on dense multi-view maps to drop bollards and sign posts. max_diameter (median\n"
      "slice width) and max_clutter (map points standing right around the cluster per cluster\n"
      "point) reject people and the vertical edges of buildings, which the DoN keeps too.";
  /// Smallest height above the local ground [m].
  double min_height = 1.5;
  /// Largest horizontal extent (a sign at the top included) [m].
  double max_xy_extent = 1.0;
  /// Largest median cross-section (slice width) [m].
  double max_diameter = 0.35;
  /// Largest angle of the principal axis to vertical [deg].
  double max_tilt_deg = 20.0;
  /// Largest gap between the cluster's lowest point and the local ground [m].
  double max_base_gap = 0.5;
  /// Largest gap when something near the cluster may hide its foot (a parked car) [m].
  double max_hidden_base_gap = 2.0;
  /// Largest clutter (map points 0.2-0.7 m around the cluster per cluster point) [ratio].
  /// 6 was chosen on the simulated training drives 2-5: 2 missed 5 of their 70 poles that 6
  /// finds at the same precision; 6-12 give the same figures there.
  double max_clutter = 6.0;

  void Visit(FieldVisitor& v) {
    v.Field("min_height", min_height, "smallest height above the local ground [m]",
            Bounds{0.0, 100.0});
    v.Field("max_xy_extent", max_xy_extent, "largest horizontal extent [m]", Bounds{0.0, 100.0});
    v.Field("max_diameter", max_diameter, "largest median cross-section (slice width) [m]",
            Bounds{0.0, 100.0});
    v.Field("max_tilt_deg", max_tilt_deg, "largest angle of the main axis to vertical [deg]",
            Bounds{0.0, 90.0});
    v.Field("max_base_gap", max_base_gap,
            "largest gap between the cluster's lowest point and the ground [m]",
            Bounds{0.0, 100.0});
    v.Field("max_hidden_base_gap", max_hidden_base_gap,
            "largest gap when an object next to it (a parked car) may hide its foot [m]",
            Bounds{0.0, 100.0});
    v.Field("max_clutter", max_clutter,
            "largest share of map points standing right around the cluster (per cluster point)",
            Bounds{0.0, 1e9});
  }
};

/// True when the cluster passes every rule.
bool IsRulePole(const ClusterGeometry& geometry, const RuleOptions& options = {});

}  // namespace landmarker

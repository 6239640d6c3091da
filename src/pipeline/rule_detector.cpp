#include "landmarker/pipeline/rule_detector.h"

namespace landmarker {

bool IsRulePole(const ClusterGeometry& g, const RuleOptions& options) {
  // clutter is NaN for wide clusters, which the extent rule rejects anyway.
  return g.height >= options.min_height && g.xy_extent <= options.max_xy_extent &&
         g.diameter <= options.max_diameter && g.tilt_deg <= options.max_tilt_deg &&
         StandsOnGround(g, options.max_base_gap, options.max_hidden_base_gap) &&
         g.clutter <= options.max_clutter;
}

}  // namespace landmarker

#include "landmarker/pipeline/rule_detector.h"

#include <gtest/gtest.h>

namespace landmarker {
namespace {

/// A 6 m lamp post of 0.2 m diameter standing free on the ground.
ClusterGeometry StandingPole() {
  ClusterGeometry g;
  g.height = 6.0;
  g.xy_extent = 0.3;
  g.diameter = 0.2;
  g.tilt_deg = 2.0;
  g.base_gap = 0.1;
  g.clutter = 0.0;
  return g;
}

TEST(RuleDetector, AcceptsAStandingPoleAndRejectsEachBrokenRule) {
  const RuleOptions rules;
  EXPECT_TRUE(IsRulePole(StandingPole(), rules));
  ClusterGeometry g = StandingPole();
  g.height = 1.0;
  EXPECT_FALSE(IsRulePole(g, rules));
  g = StandingPole();
  g.diameter = 0.5;
  EXPECT_FALSE(IsRulePole(g, rules));
  g = StandingPole();
  g.tilt_deg = 30.0;
  EXPECT_FALSE(IsRulePole(g, rules));
  g = StandingPole();
  g.clutter = rules.max_clutter + 1.0;  // a post in a hedge, the edge of a building
  EXPECT_FALSE(IsRulePole(g, rules));
  g.clutter = 0.5 * rules.max_clutter;  // a parked car or a fence beside it
  EXPECT_TRUE(IsRulePole(g, rules));
}

// A pole behind a parked car starts where the car's roof hid it: accepted up to
// max_hidden_base_gap when something near it can hide its foot, never when nothing can.
TEST(RuleDetector, FloatingPoleNeedsSomethingThatHidesItsFoot) {
  RuleOptions rules;
  ClusterGeometry g = StandingPole();
  g.base_gap = 1.2;
  EXPECT_FALSE(IsRulePole(g, rules));
  g.foot_occluded = true;
  EXPECT_TRUE(IsRulePole(g, rules));
  g.base_gap = rules.max_hidden_base_gap + 0.1;
  EXPECT_FALSE(IsRulePole(g, rules));
  rules.max_hidden_base_gap = 0.0;  // off: only the plain gap rule
  g.base_gap = 1.2;
  EXPECT_FALSE(IsRulePole(g, rules));
}

}  // namespace
}  // namespace landmarker

#pragma once
// The feature vector of one object cloud that the landmark classifier sees: ESF (640) + the
// seven eigenvalue features + metric shape features + a validity flag, in a fixed order named by
// a layout string that trained models store, so a model and the features it gets cannot disagree.

#include "landmarker/config/fields.h"
#include "landmarker/core/point_cloud.h"

#include <cstdint>
#include <string>
#include <vector>

namespace landmarker {

struct FeatureOptions {
  /// ESF random point triplets per object [count]; 20000 as in the paper.
  int esf_samples = 20000;
  /// Seed of the ESF triplet sampler (the object's points are mixed in, so features are
  /// reproducible per object and independent of thread count).
  std::int64_t esf_seed = 1;

  /// How the vertical profile's widths (slice_width_*, width_0_1m, width_1_2m) and axis_wander
  /// are measured: "rms" (twice the RMS distance to a band's mean; the shipped model) or
  /// "median" (twice the median distance to its median point: clutter against a post leaves it
  /// alone). See ProfileWidth in shape_features.h.
  std::string profile_width = "rms";
  void Visit(FieldVisitor& v) {
    v.Field("esf_samples", esf_samples,
            "ESF random point triplets per object [count]; 20000 as in the paper, fewer is faster "
            "and noisier. A model remembers the value it was trained with and uses it",
            Bounds{100, 1e6});
    v.Field("esf_seed", esf_seed, "seed of the ESF triplet sampler", Bounds{0, 9.2e18});
    v.Field("profile_width", profile_width,
            "widths of the vertical profile: rms = twice the RMS distance to a band's mean, "
            "median = twice the median distance to its median point (a fence piece or leaves "
            "against a post leave it alone). A model remembers the value it was trained with",
            {"rms", "median"});
  }
};

/// Layout identifier, e.g. "esf640+eigen7+geom21/v1"; changes whenever the vector changes.
const std::string& FeatureLayout();
/// One name per entry of the feature vector, in order ("esf_000", ..., "linearity", ...).
const std::vector<std::string>& FeatureNames();
/// Length of the feature vector (FeatureNames().size()).
std::size_t FeatureCount();
/// Index of the 0/1 flag that says whether the ESF part is valid (non-degenerate object).
std::size_t EsfValidFeatureIndex();

/// Features of one object (non-finite points are ignored). Deterministic and thread-safe. A cloud
/// with fewer than 3 distinct or only collinear points gets a zero ESF and esf_valid = 0.
std::vector<float> ComputeObjectFeatures(const PointCloud& object,
                                         const FeatureOptions& options = {});

/// Features of many objects, computed in parallel; row i belongs to objects[i].
std::vector<std::vector<float>> ComputeObjectFeatures(const std::vector<PointCloud>& objects,
                                                      const FeatureOptions& options = {});

}  // namespace landmarker

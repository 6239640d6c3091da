#pragma once
// The whole configuration: one section per pipeline stage, each an options struct owned by its
// module. YAML files map onto it 1:1 (unknown keys and bad values are errors naming the key).
// Adding a section: include the module's options header and add one line to Config::Visit.

#include "landmarker/config/fields.h"
#include "landmarker/io/cloud_io.h"
#include "landmarker/dataset/dataset_options.h"
#include "landmarker/geo/pose_options.h"
#include "landmarker/mapping/mapping_options.h"
#include "landmarker/classify/forest.h"
#include "landmarker/classify/training_samples.h"
#include "landmarker/features/object_features.h"
#include "landmarker/pipeline/detect.h"
#include "landmarker/segmentation/label_instances.h"
#include "landmarker/segmentation/segment.h"
#include "landmarker/sim/sim_options.h"
#include "landmarker/projection/label_options.h"
#include "landmarker/projection/projection_options.h"

#include <filesystem>
#include <string>
#include <vector>

namespace landmarker {

struct Config {
  CloudReadOptions io;
  DatasetOptions dataset;
  PoseOptions poses;
  MappingOptions mapping;
  FeatureOptions features;
  ForestOptions forest;
  SampleOptions training;
  OutlierOptions outliers;
  DonOptions don;
  ClusteringOptions clustering;
  ColumnOptions columns;
  StitchingOptions stitching;
  ShaftOptions shafts;
  StemOptions stems;
  ClusterGeometryOptions geometry;
  RuleOptions rules;
  DetectOptions detect;
  LabelGroundTruthOptions ground_truth;
  sim::SimOptions sim;
  ProjectionOptions projection;
  LabelOptions labels;

  void Visit(FieldVisitor& v) {
    v.Section("io", "point-cloud reading", [&](FieldVisitor& s) { io.Visit(s); });
    v.Section("dataset",
              "which drive to open (KITTI raw, KITTI odometry, rig.yaml), which frames, and how the\n"
              "LiDAR sweep is timed for deskew. Frames whose files or poses are missing are skipped\n"
              "and listed; --frames and --poses on the command line set frames / poses_file.",
              [&](FieldVisitor& s) { dataset.Visit(s); });
    v.Section("poses",
              "GNSS/INS (OXTS) fixes to poses, and pose interpolation. Raise max_gap for slow pose\n"
              "sources (1 Hz GNSS); keep max_extrapolation near half a sweep so edge scans still\n"
              "get poses without guessing beyond the data.",
              [&](FieldVisitor& s) { poses.Visit(s); });
    v.Section("mapping",
              "map building ('build-map'): cropping, deskew, accumulation, voxel downsampling.\n"
              "A smaller voxel_size keeps more detail (and memory); max_range trades far coverage\n"
              "for pose-error smear; check the consistency figure in map.json when tuning poses.",
              [&](FieldVisitor& s) { mapping.Visit(s); });
    v.Section("features",
              "object features of the classifier: ESF (640 bins) + 7 eigenvalue features + 19\n"
              "shape features. Used by 'train'; 'detect' and 'classify' always use the values stored\n"
              "in the model. Fewer esf_samples (e.g. 5000) make training and detection faster at a\n"
              "small cost in accuracy; retrain after changing them.",
              [&](FieldVisitor& s) { features.Visit(s); });
    v.Section("forest",
              "random forest training ('landmarker train'). More trees and depth fit better but\n"
              "grow the model file (.yml.gz: about 1.1 KB per tree and 1000 samples); raise\n"
              "min_sample_count to shrink it. Check every change with 'train --cv 5'.",
              [&](FieldVisitor& s) { forest.Visit(s); });
    v.Section("training",
              "training samples from labelled scans ('train --samples scans:DIR'): the clusters of\n"
              "the detection front end (and detect's candidate filter) become samples, labelled by\n"
              "the ground-truth instance eval would match them with (label_rule instance) or by\n"
              "their majority label. Widen scan_range for more (sparser) samples; lower\n"
              "min_instance_share to accept clusters that hold only part of a pole.",
              [&](FieldVisitor& s) { training.Visit(s); });
    v.Section("outliers", OutlierOptions::kSectionDoc,
              [&](FieldVisitor& s) { outliers.Visit(s); });
    v.Section("don", DonOptions::kSectionDoc,
              [&](FieldVisitor& s) { don.Visit(s); });
    v.Section("clustering", ClusteringOptions::kSectionDoc,
              [&](FieldVisitor& s) { clustering.Visit(s); });
    v.Section("columns", ColumnOptions::kSectionDoc,
              [&](FieldVisitor& s) { columns.Visit(s); });
    v.Section("stitching", StitchingOptions::kSectionDoc,
              [&](FieldVisitor& s) { stitching.Visit(s); });
    v.Section("shafts", ShaftOptions::kSectionDoc, [&](FieldVisitor& s) { shafts.Visit(s); });
    v.Section("stems", StemOptions::kSectionDoc, [&](FieldVisitor& s) { stems.Visit(s); });
    v.Section("geometry", ClusterGeometryOptions::kSectionDoc,
              [&](FieldVisitor& s) { geometry.Visit(s); });
    v.Section("rules", RuleOptions::kSectionDoc,
              [&](FieldVisitor& s) { rules.Visit(s); });
    v.Section("detect", DetectOptions::kSectionDoc,
              [&](FieldVisitor& s) { detect.Visit(s); });
    v.Section("ground_truth", LabelGroundTruthOptions::kSectionDoc,
              [&](FieldVisitor& s) { ground_truth.Visit(s); });
    v.Section("sim", sim::SimOptions::kSectionDoc, [&](FieldVisitor& s) { sim.Visit(s); });
    v.Section("projection", ProjectionOptions::kSectionDoc, [&](FieldVisitor& s) { projection.Visit(s); });
    v.Section("labels", LabelOptions::kSectionDoc, [&](FieldVisitor& s) { labels.Visit(s); });
  }
  /// Every violation of every section ("section.key: problem"); empty when valid.
  std::vector<std::string> Check();
};

/// Where the effective configuration comes from: defaults, then a YAML file, then overrides.
struct ConfigSources {
  std::filesystem::path file;            ///< empty: no file
  std::vector<std::string> overrides;    ///< "section.key=value", applied in order
};

/// Builds the effective configuration; throws Error(kConfig) naming the file or override and the
/// dotted key (with a "did you mean" suggestion for unknown keys).
Config LoadConfig(const ConfigSources& sources);
/// Applies YAML text on top of `config` (keys absent from the text keep their values).
void ApplyConfigYaml(Config& config, const std::string& yaml_text, const std::string& source_name);
/// Applies one "section.key=value" override.
void ApplyConfigOverride(Config& config, const std::string& assignment);
/// The configuration as YAML; with `comments`, each key is preceded by its doc line.
std::string ConfigToYaml(Config& config, bool comments);
/// Writes `config.yaml` into `folder` (atomically); returns the path written.
std::filesystem::path WriteEffectiveConfig(Config& config, const std::filesystem::path& folder);

}  // namespace landmarker

#pragma once
// Where training samples come from, each a "KIND:PATH" spec:
//   scans:DIR    labelled scans: SemanticKITTI (DIR/velodyne/*.bin + DIR/labels/*.label) or a
//                simulated KITTI-raw drive (velodyne_points/data/*.bin + velodyne_points/labels/
//                *.label anywhere under DIR). Objects are the clusters of the detection front end
//                (as `detect` sees them, after its candidate filter), labelled either by the
//                ground-truth instance they would be matched with (label_rule "instance": the
//                cluster holds most of a pole/trunk instance and its centroid is within
//                max_offset of it, as `eval` would match it) or by the majority of their points'
//                semantic labels ("majority": 80 pole / 81 traffic-sign -> pole, 71 trunk with
//                70 crown -> tree); everything else -> none. Aliases: semantickitti:, sim:.
//   instances:DIR  the same scans, but pole/tree objects cut out by their labels alone (clean
//                positives, no "none" samples).
//   dales:DIR    DALES objects: NNN.<ext>, class by index (000-099 building, 100-199 car,
//                200-299 fence -> none; 300-399 pole; 400-499 tree).
//   objects:DIR  one object per file, class = name of the subfolder (DIR/<class>/*.pcd|ply|xyz|
//                bin|las): the way to add a class without code.
//   A scans/instances PATH may end in "@N": use every N-th scan of it (overrides scan_step).
//   map:FILE     an accumulated map (build-map output) with ground-truth landmark positions in
//                <folder of FILE>/ground_truth/landmarks.json (a simulated drive: build-map
//                --output SIMDIR/map.pcd). Objects are the map's detect candidates, labelled as
//                `eval` would score them: matched one-to-one (closest first, within max_offset
//                in xy) to a ground-truth landmark -> its class, else none; a ground-truth
//                landmark of class "ignore" drops the candidate it matches (what the person who
//                labelled a real scan could not check). FILE may be a single scan too. Detection
//                runs on maps, and a map's objects differ from a single scan's (denser, more
//                sides seen).
//   clusters:FILE  a `detect` clusters.csv (first columns cluster_id,class; class corrected by a
//                person; empty, "?" or "ignore" rows skipped) with the clusters.pcd beside it.

#include "landmarker/config/fields.h"
#include "landmarker/core/point_cloud.h"
#include "landmarker/classify/forest.h"
#include "landmarker/io/landmarks_json.h"
#include "landmarker/segmentation/label_instances.h"
#include "landmarker/segmentation/segment.h"

#include <filesystem>
#include <string>
#include <vector>

namespace landmarker {


struct SampleOptions {
  /// How scan clusters are labelled: "instance" (the ground-truth pole/tree instance the
  /// cluster would be matched with by `eval`) or "majority" (majority semantic label).
  std::string label_rule = "instance";
  /// label_rule instance: the cluster centroid must be within this xy distance of the
  /// instance's position (eval's match distance) [m].
  double max_offset = 1.0;
  /// label_rule instance: the cluster must hold at least this share of the instance's pole or
  /// trunk points [0-1].
  double min_instance_share = 0.5;
  /// Scan clusters farther than this horizontally from the sensor are not used [m]; 0 = all.
  double scan_range = 40.0;
  /// A scan cluster's majority class must hold at least this share of its points, otherwise
  /// the cluster is ambiguous and skipped [0-1].
  double min_purity = 0.5;
  /// A cluster is a tree only with at least this many trunk points [points].
  int min_trunk_points = 5;
  /// Cross-validation group cell for scan objects without an instance id [m]: an object seen in
  /// several scans stays in one fold.
  double group_cell = 10.0;
  /// Use every n-th scan of a drive [scans].
  int scan_step = 1;
  /// Each training object of every class is added this many more times with only a random
  /// share of its points, so the forest also sees each object as a sparser sensor would
  /// (real scans are sparser than the simulated HDL-64E maps) [copies]; 0 = off.
  int thinned_copies = 0;
  /// A thinned copy keeps a share of the points drawn uniformly from [thinned_min_keep, 1) [0-1].
  double thinned_min_keep = 0.3;
  /// No thinned copy is made with fewer points than this [points].
  int thinned_min_points = 30;

  void Visit(FieldVisitor& v) {
    v.Field("label_rule", label_rule,
            "scan cluster labels: instance = the pole/tree instance eval would match it with, "
            "majority = majority semantic label",
            {"instance", "majority"});
    v.Field("max_offset", max_offset,
            "instance rule: cluster centroid within this xy distance of the instance [m]",
            kNonNegative);
    v.Field("min_instance_share", min_instance_share,
            "instance rule: share of the instance's pole/trunk points the cluster must hold",
            kUnit);
    v.Field("scan_range", scan_range,
            "use scan clusters within this horizontal distance of the sensor [m]; 0 = all",
            kNonNegative);
    v.Field("min_purity", min_purity,
            "share of a cluster's points its majority class needs; less is skipped as ambiguous",
            kUnit);
    v.Field("min_trunk_points", min_trunk_points, "trunk points a tree cluster needs [points]",
            Bounds{0, 1e9});
    v.Field("group_cell", group_cell,
            "cross-validation group cell for scan objects [m]; the same object in several scans "
            "stays in one fold",
            Bounds{0.1, 1e6});
    v.Field("scan_step", scan_step, "use every n-th scan of a drive [scans]", Bounds{1, 1e6});
    v.Field("thinned_copies", thinned_copies,
            "add each training object this many more times with a random share of its points "
            "[copies]; 0 = off",
            Bounds{0, 100});
    v.Field("thinned_min_keep", thinned_min_keep,
            "thinned copies keep a share of the points drawn from [this, 1) [0-1]",
            Bounds{0.01, 0.99});
    v.Field("thinned_min_points", thinned_min_points,
            "thinned copies have at least this many points [points]", Bounds{3, 1e9});
  }
};

/// One labelled object cloud.
struct LabelledObject {
  PointCloud cloud;
  std::string class_name;
  std::string group;   ///< cross-validation group (same physical object = same group)
  std::string source;  ///< file (and cluster) it came from
};

/// How scan objects are made: the detector's front end and its forest candidate filter (the
/// `detect.filter_*` settings), so the forest trains on the clusters `detect` will show it, and
/// how ground-truth instances are cut from the labels (the `ground_truth` settings).
struct ScanClusterSource {
  SegmentationOptions segmentation;
  LabelGroundTruthOptions ground_truth;
  double min_height = 1.0;      ///< height above the local ground at least [m]
  double max_xy_extent = 10.0;  ///< horizontal extent at most [m]
  double max_base_gap = 1.5;    ///< lowest point at most this far above the ground [m]
  double max_hidden_base_gap = 2.5;  ///< ... or this far when its foot may be hidden [m]
};

struct SampleSpec {
  std::string kind;  ///< "scans", "instances", "dales", "objects", "clusters", "map"
  std::filesystem::path path;
  std::string text;   ///< as given
  int scan_step = 0;  ///< "@N" suffix of scans/instances paths; 0 = SampleOptions::scan_step
};

/// Parses "KIND:PATH"; throws UsageError listing the kinds for an unknown one.
SampleSpec ParseSampleSpec(const std::string& text);

/// Loads the objects of one spec; throws InputError naming the path when it has none or a file
/// is unreadable. `scan_source` makes the objects of labelled scans.
std::vector<LabelledObject> LoadSamples(const SampleSpec& spec, const SampleOptions& options,
                                        const ScanClusterSource& scan_source = {});

/// DALES class of a file index (000-499), or "" for other indices.
std::string DalesClass(int index);

/// Class of a cluster from its points' SemanticKITTI words (low 16 bits used), or "" when the
/// cluster is ambiguous (majority below min_purity).
std::string ClassFromSemanticLabels(const std::vector<std::uint32_t>& labels,
                                    const SampleOptions& options);

/// Class of a cluster (point indices into a labelled scan) under the "instance" rule: the class
/// of the instance of which it holds the largest share of pole/trunk points, if that share
/// reaches min_instance_share and the cluster centroid is within max_offset of the instance;
/// "none" otherwise. `core_instance[i]` is the index into `instances` of point i's pole/trunk
/// instance, or -1.
std::string ClassFromInstances(const std::vector<std::uint32_t>& cluster,
                               const Eigen::Vector3d& cluster_centroid,
                               const std::vector<LabelledInstance>& instances,
                               const std::vector<int>& core_instance,
                               const std::vector<int>& core_size, const SampleOptions& options);

/// Labels of clusters at `clusters` (xy) from ground-truth positions: greedy one-to-one matching,
/// the closest pair first, within `max_distance` [m] (eval's rule); matched clusters get the
/// ground truth's class, the others "none".
std::vector<std::string> LabelClustersByPositions(const std::vector<Eigen::Vector2d>& clusters,
                                                  const std::vector<Eigen::Vector2d>& truth,
                                                  const std::vector<std::string>& truth_classes,
                                                  double max_distance);

/// `options.thinned_copies` copies of each object with at least 2 * thinned_min_points points,
/// each keeping a random share (uniform in [thinned_min_keep, 1), never below
/// thinned_min_points) of its points; same class and cross-validation group as the object, so
/// a copy never lands in another fold than its original. Deterministic: the draws depend only
/// on `seed` and the objects' order.
std::vector<LabelledObject> ThinnedCopies(const std::vector<LabelledObject>& objects,
                                          const SampleOptions& options, std::uint64_t seed);

/// Describes every object (parallel) and builds the training set. Classes are ordered none,
/// pole, tree first (those present), then the others alphabetically.
TrainingSet BuildTrainingSet(const std::vector<LabelledObject>& objects,
                             const FeatureOptions& feature_options);

}  // namespace landmarker

#pragma once
// Labelling a whole drive: every usable image of every selected camera is labelled with
// LabelFrame and the results are written into one output folder:
//   coco/<camera>.json          COCO instance segmentation, one file per camera; file_name is
//                               relative to the drive folder (info.image_root); image id =
//                               (camera position + 1) * 1'000'000 + frame number; annotation
//                               ids run from 1 over the whole run (unique across cameras)
//   overlays/<camera>/<frame>.png   when labels.overlays
//   yolo/labels/<camera>/<frame>.txt, yolo/images/<camera>/<frame>.<ext> (links to the drive's
//                               images) and yolo/data.yaml, when labels.yolo
//   run_summary.json            frames processed and skipped (with reasons), annotations per
//                               class and camera, drop reasons, seconds per stage
// Every file is written atomically; COCO, YOLO data.yaml and the summary appear only when the
// run completes. A landmark keeps its id (COCO landmark_id) in every frame and camera.

#include "landmarker/dataset/drive.h"
#include "landmarker/projection/frame_labeller.h"
#include "landmarker/projection/label_options.h"
#include "landmarker/projection/top_seen.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace landmarker {

/// One image to label.
struct LabelImage {
  int index = 0;                    ///< frame number
  std::filesystem::path path;
  std::int64_t stamp_ns = 0;        ///< exposure time [ns]
  Eigen::Isometry3d cam_from_map = Eigen::Isometry3d::Identity();
};

struct LabelCamera {
  CameraModel model;
  std::vector<LabelImage> images;   ///< in frame order
};

/// What to label: cameras with posed images, and the frames the drive could not use.
struct LabelJob {
  std::string sequence;             ///< drive name (COCO images.sequence)
  std::filesystem::path image_root; ///< COCO file_name is relative to this folder
  std::vector<LabelCamera> cameras;
  std::vector<SkippedFrame> skipped;  ///< listed in the summary
};

/// The job for `drive`: the cameras named in `cameras` (empty = all; an unknown name is a
/// UsageError listing the available ones), each image with cam_from_map at its exposure time.
/// Images without a pose are added to `skipped`; the drive's own skipped image frames too.
LabelJob MakeLabelJob(const Drive& drive, const std::vector<std::string>& cameras);

/// Throws InputError naming both files when the landmarks and the map are in different map
/// frames: both georeferenced with origins more than 1 cm apart. When only one of them has an
/// origin nothing can be checked (a warning says so).
void CheckSameMapFrame(const std::string& landmarks_file, const std::optional<GeoPoint>& landmarks_origin,
                       const std::string& map_file, const std::optional<GeoPoint>& map_origin);

/// The class list: `configured` first, then the other classes of the landmarks, sorted.
std::vector<std::string> ClassList(const std::vector<std::string>& configured,
                                   const std::vector<Landmark>& landmarks);

struct CameraSummary {
  std::string name;
  int images = 0;                   ///< images given to label
  int labelled = 0;                 ///< images processed
  int annotations = 0;
  std::vector<int> per_class;       ///< annotations per class (class list order)
  std::filesystem::path coco;       ///< relative to the output folder
};

struct LabelRunSummary {
  std::vector<std::string> class_names;
  std::vector<CameraSummary> cameras;
  std::vector<SkippedFrame> skipped;  ///< the job's and the run's own (missing image, size)
  FrameDrops drops;                  ///< summed over frames
  std::string point_source;          ///< LandmarkScene::source
  int landmarks = 0;
  /// Landmarks whose top the LiDAR saw / did not see / unknown (LandmarkScene::top_seen).
  int tops_seen = 0, tops_unseen = 0, tops_unknown = 0;
  /// The LiDAR's reach MarkTopsSeen estimated (set by the caller); nullopt: unknown.
  std::optional<LidarReach> lidar_reach;
  std::size_t map_points = 0;
  /// Seconds per stage, in order; the labelling stages are filled by LabelDrive, callers may
  /// put their own (map loading, index) in front.
  std::vector<std::pair<std::string, double>> seconds;
  int frames_processed() const;
  int annotations() const;
};

/// Labels every image of `job` and writes the outputs (not run_summary.json: see
/// WriteRunSummary) into `output`. Frames whose image is missing or has a size other than the
/// calibration's are skipped and listed. Throws IoError when writing fails, Error(kRuntime) when
/// cancelled.
LabelRunSummary LabelDrive(const LabelJob& job, const MapIndex& map, const LandmarkScene& scene,
                           const std::filesystem::path& output, const ProjectionOptions& projection,
                           const LabelOptions& labels);

/// run_summary.json text and writing it (atomically) into `output`.
std::string RunSummaryJson(const LabelRunSummary& summary);
void WriteRunSummary(const std::filesystem::path& output, const LabelRunSummary& summary);

}  // namespace landmarker

#pragma once
// Labelling one camera frame: the landmarks of the map as instance masks in the image.
//   1. Render the depth buffer of the whole map (grid cells culled to the frustum and range).
//   2. Project each landmark in view; a point is visible when nothing is in front of it by more
//      than the depth tolerance, or when what is in front is the landmark itself (the far side
//      of a tree crown belongs to the tree's pixels just as well).
//   3. Mask: `hull` = hull of all projected points of the landmark, `points` = its visible
//      points closed morphologically; either way pixels where something else is clearly nearer
//      than the landmark are removed.
//   4. Where masks overlap, each pixel goes to the nearer landmark; tiny and mostly hidden
//      instances are dropped; box = tight box of the mask; truncated = the mask touches the
//      image border while part of the landmark projects outside it.

#include "landmarker/dataset/camera.h"
#include "landmarker/export/mask.h"
#include "landmarker/projection/depth_buffer.h"
#include "landmarker/projection/landmark_points.h"
#include "landmarker/projection/map_index.h"
#include "landmarker/projection/projection_options.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

namespace landmarker {

/// One landmark's annotation in one image. The mask is stored cropped to its box.
struct InstanceMask {
  int landmark_index = 0;        ///< index into LandmarkScene::landmarks
  int landmark_id = 0;           ///< Landmark::id
  PixelBox box;                  ///< tight box of the mask, image coordinates
  BinaryMask mask;               ///< box.w x box.h, pixel (0, 0) = image pixel (box.x, box.y)
  std::int64_t area = 0;         ///< mask pixels
  double distance_m = 0.0;       ///< median distance camera centre -> visible points [m]
  double depth_m = 0.0;          ///< median camera depth of the visible points [m]
  double visible_fraction = 0.0; ///< visible / in-image points of the landmark
  int visible_points = 0;
  int image_points = 0;          ///< points projecting inside the image
  bool truncated = false;

  /// The mask in a full image of the given size.
  BinaryMask FullMask(int width, int height) const;
};

/// Why landmarks in view produced no annotation (counts for the run summary).
struct FrameDrops {
  int not_in_image = 0;          ///< in the frustum box test but no point inside the image
  int hidden = 0;                ///< too few visible points or too low a visible fraction
  int small = 0;                 ///< mask smaller than min_area_px after overlap resolution
};

struct FrameTimings {
  double depth_ms = 0.0;         ///< depth buffer of the map
  double landmarks_ms = 0.0;     ///< per landmark: projection, visibility, mask, occlusion cut
  double overlap_ms = 0.0;       ///< overlap resolution and final instances
};

struct FrameLabels {
  std::vector<InstanceMask> instances;  ///< in landmark order
  DepthBuffer depth;                    ///< the frame's depth buffer (centres when asked)
  DepthRenderStats depth_stats;
  FrameDrops drops;
  FrameTimings timings;
};

struct LabelFrameInput {
  const MapIndex& map;
  const LandmarkScene& scene;
  const CameraModel& camera;
  Eigen::Isometry3d cam_from_map = Eigen::Isometry3d::Identity();
  bool keep_depth_centres = false;  ///< fill DepthBuffer::centres (for --overlay-points)
};

/// Labels one frame (deterministic; the depth buffer and the landmarks are processed in
/// parallel with OpenMP).
FrameLabels LabelFrame(const LabelFrameInput& input, const ProjectionOptions& options = {});

}  // namespace landmarker

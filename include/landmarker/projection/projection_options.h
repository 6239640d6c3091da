#pragma once
// The `projection` configuration section: how map landmarks become per-image instance masks
// (range limits, the depth buffer's point splats, occlusion tolerance, the mask method and the
// rules that drop tiny or mostly hidden instances).

#include "landmarker/config/fields.h"

#include <string>
#include <vector>

namespace landmarker {

struct ProjectionOptions {
  static constexpr const char* kSectionDoc =
      "labelling ('label'): map landmarks to instance masks in each camera image. A depth buffer\n"
      "of the whole map (point splats sized by footprint and surface angle, gaps between scan\n"
      "lines filled) decides what is visible. If landmarks bleed through walls or cars, raise\n"
      "splat_scale or hole_fill_px; if thin poles behind or between things lose pixels, lower\n"
      "splat_scale or hole_fill_px.\n"
      "depth_tolerance_* decide how far behind the nearest surface a point may be and still\n"
      "count as visible. mask_method hull follows the outline of all the landmark's points (best\n"
      "when the map saw it well), points only its visible points; thin tilted parts (branches,\n"
      "lamp arms) are drawn as segments rather than hulled: if masks fill the space between\n"
      "branches and trunk, lower thin_part_min_elongation; thin_part_radius_m 0 turns it off.\n"
      "Points from clusters or the cylinder grow into connected, non-planar map points above\n"
      "grow_min_height_m (clusters miss branches); if masks spread into fences or bushes that\n"
      "touch a landmark, lower grow_reach_m (0 turns growth off). Weeds at a landmark's foot\n"
      "that joined its cluster are cut off within foot_band_m of the base; if a mask's foot is\n"
      "still too wide, raise it (0 turns the trim off).\n"
      "min_area_px and min_visible_fraction drop tiny or mostly hidden instances.";
  /// Map points and landmarks further than this from the camera are ignored [m].
  double max_range_m = 80.0;
  /// Points closer than this in front of the camera are ignored (near plane) [m].
  double min_depth_m = 0.5;
  /// Side of the spatial grid cells the map is sorted into for frustum culling [m].
  double grid_cell_m = 4.0;
  /// Footprint of one map point (the surface it stands for, ~ the point spacing) [m];
  /// 0 = estimate it per region from the map's density (see footprint_voxel_m).
  double footprint_m = 0.0;
  /// Voxel side of the density estimate: spacing = voxel / sqrt(points in the voxel) [m].
  double footprint_voxel_m = 0.5;
  /// Estimated footprints are clamped to [footprint_min_m, footprint_max_m] [m].
  double footprint_min_m = 0.005;
  double footprint_max_m = 0.4;
  /// Splat side in the depth buffer = splat_scale * focal * footprint / depth [-].
  double splat_scale = 1.25;
  /// Largest splat side [px] (bounds the cost of points right in front of the camera).
  int max_splat_px = 24;
  /// Depth-buffer hole filling: a pixel with something nearer within this many pixels both above
  /// and below it (or left and right) takes the farther of the two: it is a gap between scan
  /// lines, not a view through the surface. 0 = off [px]. 3 bridges gaps of up to 6 px (scan
  /// lines are 5-7 px apart in the image); 6 also filled the view of a far pole between two
  /// trunks 6-12 px apart (simulated drive 1's far forest), which hid it: observed-part mask /
  /// box IoU with ground-truth landmarks 0.811 / 0.890 -> 0.824 / 0.896 (seed 1), 0.828 /
  /// 0.876 -> 0.829 / 0.877 (seed 2); 0 lets landmarks show through scan-line gaps (seed 1 box
  /// 0.862).
  int hole_fill_px = 3;
  /// A landmark point is hidden when the depth buffer holds something nearer by more than
  /// max(depth_tolerance_m, depth_tolerance_rel * depth) [m], [-].
  double depth_tolerance_m = 0.4;
  double depth_tolerance_rel = 0.03;
  /// How a landmark's mask is made: "hull" (hull of all its projected points, minus pixels where
  /// something else is in front) or "points" (its visible points + morphological closing).
  std::string mask_method = "hull";
  /// Hull shape for mask_method = hull: "concave" (closing with a disc of
  /// concave_edge_factor * point spacing, holes filled) or "convex".
  std::string hull_shape = "concave";
  /// In a mask each projected point covers a square of this many footprints (a LiDAR point
  /// stands for the surface around it, so the outermost points lie inside the true outline;
  /// range noise pushes some outside it, so a third to a half of a footprint fits best: on the
  /// simulated drive, seed 1, 0.35 gave mask IoU 0.784 against 0.777 for 0.5, 0.759 for 0.75
  /// and 0.75 for 1.0) [-].
  double point_extent = 0.35;
  /// Range noise: a map of many sweeps holds the outermost noise samples of each surface
  /// patch, which widen the masks of near poles and trunks on the side earlier sweeps hit
  /// head-on. Each landmark point lying more than half its neighbourhood's spread off the
  /// plane through its neighbours within this radius (where they form a surface) is pulled
  /// back to that distance before the masks are made (see surface_noise.h); 0 = off [m].
  /// Off by default: on the simulated drives with the true landmark points, 0.1 gave mask /
  /// box IoU 0.805 / 0.890 (seed 1; above 3200 px 0.833 against 0.808), 0.828 / 0.879
  /// (seed 2) and 0.872 / 0.882 (plain scene) against 0.802 / 0.889, 0.821 / 0.876 and
  /// 0.870 / 0.879, but with detected landmarks it lost matches at IoU 0.5 (seed 1: our
  /// annotations without a true counterpart 14.8 % -> 19.2 %) and the large ones gained
  /// nothing; 0.12 was as good, 0.15 worse, 0.05 finds too few neighbours in a 5 cm map.
  double surface_noise_radius_m = 0.0;
  /// Concave hull masks reach this share of the landmark's median gap between rows of points
  /// (the scan-line spacing) above the topmost point of each column: the surface the top line
  /// hit goes on towards the line above, which missed it, and half way is the best guess (it
  /// goes on much further where the LiDAR's field of view ends). On the simulated drives 0.5
  /// gave mask IoU 0.792 / 0.870 / 0.821 (seed 1 / plain scene / seed 2) against 0.784 /
  /// 0.852 / 0.819 without it; 0.25-1.0 were within 0.01. Not below the lowest point: there
  /// the landmark meets the ground (0.25 there cost 0.02) [-].
  double top_extension = 0.5;
  /// COCO's top_seen: a landmark's top counts as seen when, from some scan of the drive, its
  /// highest point lay this far below the LiDAR's highest elevation (estimated from the map)...
  /// [deg]
  double top_seen_margin_deg = 0.4;
  /// ... and this far short of its range [m]. On the three simulated labelling drives (GT
  /// landmarks) 0.4 deg / 2 m flag all 63 landmarks whose top the map lacks (true top more than
  /// 0.3 m above the map's) and call 8 of the 13 others seen; the 5 missed are posts of 2.3-3.1 m
  /// that the top line passed within 0.4 deg. 0.2 deg / 2 m: 61 of 63 and 8; 0.1 deg: 61 and 9.
  double top_seen_margin_range_m = 2.0;
  /// Hull masks take only a landmark's body; points on thin tilted parts (branches, lamp arms)
  /// are drawn as segments between neighbours along their line, since a hull over them covers
  /// the background between branch and trunk. Neighbourhood (of the landmark's own points) in
  /// which a point's shape is judged; 0 = no thin parts [m].
  double thin_part_radius_m = 0.3;
  /// Thin part: largest spread of the neighbourhood across its main axis (square root of the
  /// middle covariance eigenvalue) [m].
  double thin_part_max_spread_m = 0.04;
  /// Thin part: smallest ratio of the spread along the main axis to the spread across it [-].
  double thin_part_min_elongation = 3.0;
  /// Thin part: smallest angle of the main axis to vertical (thin vertical shafts hull well,
  /// and drawn as segments they would lose width) [deg].
  double thin_part_min_tilt_deg = 20.0;
  /// Thin part: points whose neighbourhood is too small to show a shape are judged again in
  /// one this many times wider, and segments link up to that radius (a far branch is hit in
  /// short patches, one per scan line, further apart than thin_part_radius_m). On the
  /// simulated drives 1.75 gave mask / box IoU 0.802 / 0.889 (seed 1) and 0.821 / 0.876
  /// (seed 2) against 0.792 / 0.881 and 0.821 / 0.863 without; 1.5 tied on seed 1 and lost
  /// box IoU on seed 2 (0.870), 2 lost mask IoU on seed 1 (0.793); 1 = off [-].
  double thin_part_wide_factor = 1.75;
  /// Concave hull: disc diameter in units of the landmark's projected point spacing [-].
  double concave_edge_factor = 4.0;
  /// Points method: closing kernel in units of the projected point spacing [-].
  double closing_factor = 2.0;
  /// Smallest/largest morphological kernel [px].
  int min_kernel_px = 3;
  int max_kernel_px = 41;
  /// Instances with fewer mask pixels are dropped [px].
  int min_area_px = 40;
  /// Instances whose visible share of in-image points is lower are dropped [-].
  double min_visible_fraction = 0.1;
  /// Instances with fewer visible points are dropped [-].
  int min_visible_points = 5;
  /// Where each landmark's 3D points come from: auto (clusters.pcd beside the landmarks file,
  /// else map points whose label instance id is the landmark id, else the cylinder), clusters,
  /// labels or cylinder (map points inside the landmark's vertical cylinder).
  std::string landmark_points = "auto";
  /// Cylinder rule: margin added to the radius and to both ends [m].
  double cylinder_margin_m = 0.2;
  /// Clusters: in the foot band (this high above the landmark's base) only cluster points within
  /// the stem's radius of its axis (both measured on the cluster just above the band) belong to
  /// the landmark: grass, weeds and litter at the foot join detect's cluster and widen the mask.
  /// 0 = keep them [m].
  double foot_band_m = 0.4;
  /// Clusters: add the map points inside the stem's cylinder (the same radius and axis) above
  /// the foot band: DoN keeps only part of a pole's points, which leaves holes in its mask.
  bool stem_fill = true;
  /// Masks include the silhouette of the landmark's stem, a stack of cylinders fitted to its
  /// points (projection/stem_model.h): the LiDAR often saw only the side of a pole or trunk
  /// that faced it, and a camera elsewhere sees the far edge too.
  bool stem_silhouette = true;
  /// The stem's radius is fitted to the points' ranges along the LiDAR's rays where the map
  /// tells each point's scan (its source channel) and the drive the scan's pose: range noise
  /// makes the plain circle fit of a thin pole 5-20 % thin (stem_circle.h).
  bool stem_along_rays = true;
  /// Hull masks: landmark points within the stem's radius plus this of its axis are drawn by
  /// the stem's silhouette alone, not hulled with the rest. A map of many sweeps holds range
  /// noise along the LiDAR's rays; at the edge of the stem the LiDAR saw, those rays graze it,
  /// and a camera elsewhere sees the noise beside the stem, which widened every mask of a near
  /// stem. Negative = hull them as well [m].
  double stem_points_margin_m = 0.05;
  /// ... only where the stem's silhouette is at least this wide: narrower ones are within a
  /// pixel of the fit's error (the radius is good to about 5 mm when the map tells each point's
  /// scan, 1-3 cm thin without), and the hull of the points is the better outline there [px].
  double stem_points_min_px = 4.0;
  /// Landmark points from clusters or the cylinder grow into the map points connected to them
  /// (detect's clusters miss thin low branches and the lower edge of crowns; the cylinder of a
  /// tree holds only its trunk): map points at most grow_step_m apart, at most grow_reach_m of
  /// such steps from the landmark's own points, at least grow_min_height_m above its base or
  /// above the level ground around it, where that is lower (a far tree's cluster may start at
  /// its low branches; ground, kerbs, hedges, parked cars and weeds at its foot stay out), not
  /// on a planar surface (walls, roofs; points along a line, one side of a thin branch, do not
  /// count as one), in no other landmark's voxels. grow_reach_m = 0: no
  /// growth [m].
  double grow_reach_m = 3.0;
  /// Growth: largest gap between connected map points [m].
  double grow_step_m = 0.2;
  /// Growth: ... at least this times the landmark's distance from the nearest position of the
  /// LiDAR while it scanned the map (scan lines lie a fixed angle apart, so a far landmark's
  /// points lie further apart: 0.011 is 1.5 line gaps of a 64-line LiDAR, 0.43 deg; a
  /// 16-line one with 2 deg wants about 0.05); 0 = grow_step_m everywhere [m/m].
  double grow_step_per_range = 0.011;
  /// Growth: grown points stand at least this high above the landmark's base (or the level
  /// ground around it, where lower) [m].
  double grow_min_height_m = 1.5;
  /// Growth starts from the surface of the landmark's fitted stem as well, and passes through
  /// (without taking) planar map points within two radii of it: a branch that leaves a trunk on
  /// the side the LiDAR did not see starts a trunk's width away from every map point of the
  /// trunk, in voxels its root and the trunk's edge make planar. With the scan positions, map
  /// points off the side of the stem that no scan position saw are taken up to a radius plus a
  /// step from its surface: the trunk hides such a branch near its root from everywhere
  /// (simulated drive 1, tree GT 18, first seen 0.41 m out: detected masks' box IoU 0.54 ->
  /// 0.92) [-].
  bool grow_from_stem = true;
  /// Distorted cameras: accept points whose normalised radius is at most this factor times the
  /// radius of the image corners (and where the distortion polynomial is still monotonic) [-].
  double distortion_radius_factor = 1.15;

  void Visit(FieldVisitor& v) {
    v.Field("max_range_m", max_range_m, "ignore map points and landmarks further away [m]",
            Bounds{1.0, 1e4});
    v.Field("min_depth_m", min_depth_m, "near plane: ignore points closer in front of the camera [m]",
            Bounds{0.01, 100.0});
    v.Field("grid_cell_m", grid_cell_m, "cell side of the culling grid the map is sorted into [m]",
            Bounds{0.5, 100.0});
    v.Field("footprint_m", footprint_m,
            "surface one map point stands for (~ point spacing) [m]; 0 = estimate from density",
            Bounds{0.0, 10.0});
    v.Field("footprint_voxel_m", footprint_voxel_m,
            "voxel of the density estimate: spacing = voxel / sqrt(points in voxel) [m]",
            Bounds{0.05, 10.0});
    v.Field("footprint_min_m", footprint_min_m, "lower clamp of estimated footprints [m]",
            Bounds{0.001, 10.0});
    v.Field("footprint_max_m", footprint_max_m, "upper clamp of estimated footprints [m]",
            Bounds{0.001, 10.0});
    v.Field("splat_scale", splat_scale,
            "depth-buffer splat side = splat_scale * focal * footprint / depth [-]",
            Bounds{0.1, 10.0});
    v.Field("max_splat_px", max_splat_px, "largest splat side [px]", Bounds{1, 256});
    v.Field("hole_fill_px", hole_fill_px,
            "fill depth-buffer gaps enclosed by nearer pixels within this distance on both sides "
            "(gaps between scan lines); 0 = off [px]",
            Bounds{0, 64});
    v.Field("depth_tolerance_m", depth_tolerance_m,
            "occlusion: a point is hidden when something is nearer by more than "
            "max(depth_tolerance_m, depth_tolerance_rel * depth) [m]",
            Bounds{0.0, 100.0});
    v.Field("depth_tolerance_rel", depth_tolerance_rel,
            "occlusion: relative depth tolerance (see depth_tolerance_m) [-]", kUnit);
    v.Field("mask_method", mask_method,
            "hull = hull of all projected landmark points minus occluded pixels; points = "
            "visible points + morphological closing",
            {"hull", "points"});
    v.Field("hull_shape", hull_shape,
            "hull method: concave (closing by a disc, holes filled) or convex",
            {"concave", "convex"});
    v.Field("point_extent", point_extent,
            "side of the square each projected point covers in a mask, in footprints [-]",
            Bounds{0.0, 10.0});
    v.Field("surface_noise_radius_m", surface_noise_radius_m,
            "landmark points far off the plane through their neighbours within this radius "
            "(where these form a surface) are pulled back towards it: takes off the outer "
            "shell of range noise that a map of many sweeps holds; 0 = off [m]",
            Bounds{0.0, 1.0});
    v.Field("top_extension", top_extension,
            "concave hull masks reach this share of the landmark's median gap between rows of "
            "points (the scan-line spacing) above each column's topmost point [-]",
            Bounds{0.0, 5.0});
    v.Field("top_seen_margin_deg", top_seen_margin_deg,
            "COCO top_seen: a landmark's top counts as seen when, from some scan, its highest "
            "point lay this far below the LiDAR's highest elevation (estimated from the map) [deg]",
            Bounds{0.0, 10.0});
    v.Field("top_seen_margin_range_m", top_seen_margin_range_m,
            "top_seen: ... and this far short of the LiDAR's range [m]", Bounds{0.0, 100.0});
    v.Field("thin_part_radius_m", thin_part_radius_m,
            "hull method: neighbourhood in which a landmark point is judged to lie on a thin "
            "part (branch, arm), drawn as segments instead of hulled; 0 = off [m]",
            Bounds{0.0, 5.0});
    v.Field("thin_part_max_spread_m", thin_part_max_spread_m,
            "thin part: largest spread of the neighbourhood across its main axis [m]",
            Bounds{0.0, 1.0});
    v.Field("thin_part_min_elongation", thin_part_min_elongation,
            "thin part: smallest ratio of the spread along the axis to the spread across [-]",
            Bounds{1.0, 100.0});
    v.Field("thin_part_min_tilt_deg", thin_part_min_tilt_deg,
            "thin part: smallest angle of the axis to vertical (vertical shafts are hulled) [deg]",
            Bounds{0.0, 90.0});
    v.Field("thin_part_wide_factor", thin_part_wide_factor,
            "thin part: points whose neighbourhood is too small to show a shape are judged again "
            "in one this many times wider, and segments link up to that radius (far branches); "
            "1 = off [-]",
            Bounds{1.0, 10.0});
    v.Field("concave_edge_factor", concave_edge_factor,
            "concave hull disc diameter in projected point spacings [-]", Bounds{1.0, 50.0});
    v.Field("closing_factor", closing_factor,
            "points method closing kernel in projected point spacings [-]", Bounds{0.5, 50.0});
    v.Field("min_kernel_px", min_kernel_px, "smallest morphological kernel [px]", Bounds{1, 255});
    v.Field("max_kernel_px", max_kernel_px, "largest morphological kernel [px]", Bounds{1, 255});
    v.Field("min_area_px", min_area_px, "drop instances with fewer mask pixels [px]",
            Bounds{1, 1e9});
    v.Field("min_visible_fraction", min_visible_fraction,
            "drop instances whose visible share of in-image points is lower [-]", kUnit);
    v.Field("min_visible_points", min_visible_points, "drop instances with fewer visible points",
            Bounds{1, 1e9});
    v.Field("landmark_points", landmark_points,
            "source of each landmark's 3D points: auto (clusters.pcd beside the landmarks, else "
            "map labels whose instance id is the landmark id, else cylinder), clusters, labels, "
            "cylinder (map points inside the base/height/diameter cylinder)",
            {"auto", "clusters", "labels", "cylinder"});
    v.Field("cylinder_margin_m", cylinder_margin_m,
            "cylinder rule: margin added to the radius and both ends [m]", Bounds{0.0, 10.0});
    v.Field("foot_band_m", foot_band_m,
            "clusters: in this band above the base keep only points within the stem's radius "
            "(weeds and grass at the foot are not the landmark); 0 = off [m]",
            Bounds{0.0, 2.0});
    v.Field("stem_fill", stem_fill,
            "clusters: add the map points inside the stem's cylinder above the foot band (DoN "
            "keeps only part of a pole)");
    v.Field("stem_silhouette", stem_silhouette,
            "masks include the silhouette of the stem's fitted cylinders (the LiDAR often saw "
            "only one side of a pole or trunk)");
    v.Field("stem_along_rays", stem_along_rays,
            "the stem's radius is fitted to the points' ranges along the LiDAR's rays where the "
            "map has a source channel (range noise makes a thin pole's plain circle fit thin)");
    v.Field("stem_points_margin_m", stem_points_margin_m,
            "hull masks: points within the stem's radius plus this of its axis are drawn by the "
            "stem's silhouette only, not hulled (their range noise widened masks); negative = "
            "hull them too [m]",
            Bounds{-1.0, 1.0});
    v.Field("stem_points_min_px", stem_points_min_px,
            "... only where the stem's silhouette is at least this wide (narrower ones are "
            "within a pixel of the fitted radius's error) [px]",
            Bounds{0.0, 1e4});
    v.Field("grow_reach_m", grow_reach_m,
            "landmark points from clusters or the cylinder grow into connected map points up to "
            "this far (branches, crown edges detect missed); 0 = off [m]",
            Bounds{0.0, 20.0});
    v.Field("grow_step_m", grow_step_m, "growth: largest gap between connected map points [m]",
            Bounds{0.01, 2.0});
    v.Field("grow_step_per_range", grow_step_per_range,
            "growth: ... at least this times the landmark's distance from the nearest LiDAR "
            "position of the map's scans (a far landmark's points lie as far apart as the scan "
            "lines there: 0.011 = 1.5 line gaps of a 64-line LiDAR; 16 lines: about 0.05); "
            "0 = grow_step_m everywhere [m/m]",
            Bounds{0.0, 0.2});
    v.Field("grow_min_height_m", grow_min_height_m,
            "growth: only into points this high above the landmark's base or the level ground "
            "around it, where lower (keeps ground, hedges, cars and weeds out) [m]",
            Bounds{0.0, 20.0});
    v.Field("grow_from_stem", grow_from_stem,
            "growth also starts from the fitted stem's surface and passes planar points near it, "
            "and takes points up to a radius plus a step off the side of the stem no scan saw "
            "(branches leaving the trunk's unseen side)");
    v.Field("distortion_radius_factor", distortion_radius_factor,
            "distorted cameras: keep points up to this factor x the image corners' normalised "
            "radius (and only where the distortion is monotonic) [-]",
            Bounds{1.0, 3.0});
  }

  /// Field violations plus cross-field rules ("key: problem").
  std::vector<std::string> Check() {
    auto problems = CheckFields(*this);
    if (footprint_min_m > footprint_max_m) {
      problems.push_back("footprint_min_m: must not exceed footprint_max_m");
    }
    if (min_kernel_px > max_kernel_px) problems.push_back("min_kernel_px: must not exceed max_kernel_px");
    if (min_depth_m >= max_range_m) problems.push_back("min_depth_m: must be below max_range_m");
    return problems;
  }
};

}  // namespace landmarker

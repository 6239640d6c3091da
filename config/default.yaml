# landmarker configuration. Every key, its meaning, unit and default value.
# Override with --config FILE (any subset of keys) and --set section.key=value.
# Regenerate this file with: landmarker print-config > config/default.yaml

# point-cloud reading
io:
  # cloud file format; auto = by extension and magic bytes (one of: auto, pcd, ply, bin, xyz, las)
  format: "auto"
  # shift points to a local double-precision origin when |coordinate| exceeds this [m]
  shift_threshold: 10000.0

# which drive to open (KITTI raw, KITTI odometry, rig.yaml), which frames, and how the
# LiDAR sweep is timed for deskew. Frames whose files or poses are missing are skipped
# and listed; --frames and --poses on the command line set frames / poses_file.
dataset:
  # drive layout; auto = detect from the folder (one of: auto, kitti_raw, kitti_odometry, rig)
  kind: "auto"
  # KITTI raw: drive to open when --input is a date folder ("0001" or the folder name)
  drive: ""
  # frames A:B[:S] (frame numbers A..B inclusive, every S-th); "" = all
  frames: ""
  # KITTI odometry poses (3x4 per line, cam0 frame); "" = dataset/poses/NN.txt
  poses_file: ""
  # per-point sweep time for deskew: auto (KITTI raw azimuth, odometry none, rig as declared), azimuth, none (one of: auto, azimuth, none)
  point_time: "auto"
  # spin direction seen from above of an azimuth-timed LiDAR (KITTI's HDL-64E: clockwise) (one of: counter_clockwise, clockwise)
  lidar_rotation: "clockwise"
  # sweep duration for formats without sweep start/end stamps [s]
  sweep_period: 0.1
  # compare every image's size (from its header) with the calibrated camera size
  check_image_size: true

# GNSS/INS (OXTS) fixes to poses, and pose interpolation. Raise max_gap for slow pose
# sources (1 Hz GNSS); keep max_extrapolation near half a sweep so edge scans still
# get poses without guessing beyond the data.
poses:
  # enu = WGS84 tangent plane at the origin; kitti_mercator = KITTI devkit/pykitti poses (one of: enu, kitti_mercator)
  convention: "enu"
  # geodetic origin of the map frame [latitude deg, longitude deg, altitude m]; [] = the first GNSS/OXTS fix used
  origin: []
  # pose samples further apart than this leave a hole (no pose, frames dropped) [s]
  max_gap: 0.2
  # how far beyond the first/last pose sample poses are extrapolated [s]
  max_extrapolation: 0.1

# map building ('build-map'): cropping, deskew, accumulation, voxel downsampling.
# A smaller voxel_size keeps more detail (and memory); max_range trades far coverage
# for pose-error smear; check the consistency figure in map.json when tuning poses.
mapping:
  # per-point motion compensation: auto (when points are timed), on, off (one of: auto, on, off)
  deskew: "auto"
  # drop points further than this from the LiDAR [m]
  max_range: 50.0
  # ego vehicle box in the LiDAR frame [xmin, xmax, ymin, ymax, zmin, zmax] (m); rig.yaml lidar.ego_box overrides
  ego_box: [-3.0, 2.8, -1.7, 1.7, -3.0, 0.5]
  # voxel edge of the downsampling hash grid; each voxel keeps its centroid (0 = off) [m]
  voxel_size: 0.05
  # cross-scan consistency: median nearest-neighbour distance between non-ground
  # points of different scans, before downsampling (a pose-quality figure)
  consistency:
    # measure when the map has at most this many scans (0 = never)
    max_scans: 30
    # ground removal grid cell [m]
    ground_cell: 1.0
    # points less than this above their cell's lowest point are ground [m]
    ground_height: 0.3
    # nearest neighbours further than this are not overlap and are ignored [m]
    max_distance: 1.0
    # query points at most (even subsample)
    max_queries: 100000
    # compare each scan with this many scans nearest to it in time order
    neighbour_scans: 4

# object features of the classifier: ESF (640 bins) + 7 eigenvalue features + 19
# shape features. Used by 'train'; 'detect' and 'classify' always use the values stored
# in the model. Fewer esf_samples (e.g. 5000) make training and detection faster at a
# small cost in accuracy; retrain after changing them.
features:
  # ESF random point triplets per object [count]; 20000 as in the paper, fewer is faster and noisier. A model remembers the value it was trained with and uses it
  esf_samples: 20000
  # seed of the ESF triplet sampler
  esf_seed: 1
  # widths of the vertical profile: rms = twice the RMS distance to a band's mean, median = twice the median distance to its median point (a fence piece or leaves against a post leave it alone). A model remembers the value it was trained with (one of: rms, median)
  profile_width: "rms"

# random forest training ('landmarker train'). More trees and depth fit better but
# grow the model file (.yml.gz: about 1.1 KB per tree and 1000 samples); raise
# min_sample_count to shrink it. Check every change with 'train --cv 5'.
forest:
  # trees in the forest [count]; more gives smoother scores and a larger model file
  trees: 200
  # maximum tree depth [levels]; OpenCV's default 5 underfits ~670 features
  max_depth: 20
  # nodes with fewer training samples are not split [count]; raise it to shrink the model and smooth scores
  min_sample_count: 4
  # features tried per split [count]; 0 = sqrt(count)
  active_vars: 160
  # weight samples by 1/class frequency so rare classes are not outvoted
  balance_classes: true
  # training seed (sample order and OpenCV RNG)
  seed: 1

# training samples from labelled scans ('train --samples scans:DIR'): the clusters of
# the detection front end (and detect's candidate filter) become samples, labelled by
# the ground-truth instance eval would match them with (label_rule instance) or by
# their majority label. Widen scan_range for more (sparser) samples; lower
# min_instance_share to accept clusters that hold only part of a pole.
training:
  # scan cluster labels: instance = the pole/tree instance eval would match it with, majority = majority semantic label (one of: instance, majority)
  label_rule: "instance"
  # instance rule: cluster centroid within this xy distance of the instance [m]
  max_offset: 1.0
  # instance rule: share of the instance's pole/trunk points the cluster must hold
  min_instance_share: 0.5
  # use scan clusters within this horizontal distance of the sensor [m]; 0 = all
  scan_range: 40.0
  # share of a cluster's points its majority class needs; less is skipped as ambiguous
  min_purity: 0.5
  # trunk points a tree cluster needs [points]
  min_trunk_points: 5
  # cross-validation group cell for scan objects [m]; the same object in several scans stays in one fold
  group_cell: 10.0
  # use every n-th scan of a drive [scans]
  scan_step: 1
  # add each training object this many more times with a random share of its points [copies]; 0 = off
  thinned_copies: 0
  # thinned copies keep a share of the points drawn from [this, 1) [0-1]
  thinned_min_keep: 0.3
  # thinned copies have at least this many points [points]
  thinned_min_points: 30

# statistical outlier removal before the normals (PCL's rule: drop points whose mean
# distance to their mean_k neighbours exceeds mean + std_multiplier * sigma). Raise
# std_multiplier (or disable) on sparse maps where thin poles lose points; lower it for
# noisy clouds with many isolated returns.
outliers:
  # remove statistical outliers before the normals
  enabled: true
  # neighbours averaged per point (the point itself excluded) [count]
  mean_k: 20
  # keep points with mean neighbour distance <= mean + this * sigma [sigmas]
  std_multiplier: 2.0

# Difference of Normals: normals at radius_small and radius_large, |DoN| = |n_s - n_l| / 2,
# points above threshold are kept (ground and facades go). radius_small ~ the objects'
# cross-section (0.1-0.3 m for poles), radius_large ~ 10x that. A lower threshold keeps
# more of poles seen from one side (single scans); a higher one removes more of cars
# and bushes. 'consistent' orientation needs no viewpoint and is right for maps.
# Points whose radius_large neighbourhood is a vertical line (linearity >= line_linearity,
# axis within line_max_tilt_deg of vertical) are kept too: free-standing thin poles, whose
# |DoN| is near 0 above the ground. line_linearity 1 turns this off. Likewise points
# whose radius_small neighbourhood is a vertical line (small_line_linearity): a thin post
# under a sign board, whose large neighbourhood the board makes a plane.
don:
  # small normal radius [m]; about the cross-section of the objects to keep
  radius_small: 0.2
  # large normal radius [m]; about the size of the flat surfaces to remove (ratio ~10)
  radius_large: 2.0
  # keep points with |DoN| above this [0-1]; lower keeps more of curved surfaces
  threshold: 0.25
  # normal orientation: consistent = large normal flipped to the small one's side (viewpoint-free), viewpoint = both towards 'viewpoint' (PCL) (one of: consistent, viewpoint)
  orientation: "consistent"
  # shared viewpoint for orientation 'viewpoint' [m, map frame]
  viewpoint: [0.0, 0.0, 0.0]
  # large-radius normals: take voxels crossed by the sphere whole by their centroid (much faster, >99% of |DoN| within 0.05 of exact)
  approximate_large: true
  # also keep points whose radius_large neighbourhood is a line this straight ((l1-l2)/l1) [0-1]; 1 = off
  line_linearity: 0.9
  # ... and whose line is within this angle of vertical [deg]
  line_max_tilt_deg: 15.0
  # also keep points whose radius_small neighbourhood is a vertical line this straight (a post under a sign board) [0-1]; 1 = off
  small_line_linearity: 0.95

# Euclidean clustering of the DoN points. tolerance is the trade-off of the method: large
# enough to keep a sparse pole (far from the sensor: vertical ring spacing) in one piece,
# small enough not to join it to a hedge or wall beside it; the paper explored
# 0.15-0.4 m. min_points drops clutter; max_points drops huge merged blobs.
clustering:
  # points closer than this join a cluster [m]; larger keeps sparse poles whole, smaller separates a pole from a hedge next to it
  tolerance: 0.25
  # smallest cluster kept [points]
  min_points: 50
  # largest cluster kept [points]; larger ones are dropped
  max_points: 200000

# column extraction from wide clusters: a narrow top (radius) with free space around it
# (nothing between radius and 2 x radius in the top band) is cut out as a cylinder of
# that radius. Separates poles from the hedges, fences and cars they touch. A top free
# within 2 x narrow_radius whose surroundings within 2 x radius hold only other such tops
# (two posts under one board) is cut out with narrow_radius. Raise radius for wide signs;
# raise top_band to demand more free space.
columns:
  # cut pole-like columns out of wide clusters
  enabled: true
  # radius of the cut-out cylinder around a column's axis [m]
  radius: 0.4
  # a top not free at radius is tried again with this radius (0 = never) [m]
  narrow_radius: 0.2
  # height of the top band that must be free around it [m]
  top_band: 0.5
  # share of the top band's points allowed between radius and 2 x radius [0-1]
  max_clutter: 0.1
  # a column spans at least this height [m]
  min_height: 1.0
  # a column has at least this many points
  min_points: 10

# stitching of vertically fragmented clusters (a pole cut by an occluding car): two
# near-vertical fragments whose facing ends are within max_xy_distance in xy and
# max_gap in z are joined; with any_shape_above the upper one may be wider (a sign
# board or a crown over its shaft). Raise max_gap for maps with long occlusions.
stitching:
  # join vertically fragmented clusters
  enabled: true
  # largest horizontal offset between the facing ends of two fragments [m]
  max_xy_distance: 0.4
  # largest vertical gap between fragments (overlaps up to 0.5 m accepted) [m]
  max_gap: 1.5
  # fragments must be within this of vertical [deg]
  max_tilt_deg: 20.0
  # smallest fragment considered for stitching [points]
  min_fragment_points: 10
  # a near-vertical fragment also joins a wider one above it (a shaft under its sign board, a trunk under its crown)
  any_shape_above: true

# shaft continuation (a sign post under a tree whose upper part joined the tree's cluster):
# a thin, upright fragment (at most max_width wide, at least min_height tall) takes from
# another cluster the points that continue its shaft: starting within seed_radius of its
# axis and at most max_gap above its top, grown by clustering-tolerance steps inside a
# cylinder of radius around the axis. The other cluster must stand elsewhere (its foot at
# least min_separation from the axis); what is left of it is clustered again.
shafts:
  # give a shaft fragment the points that continue it in another cluster
  enabled: true
  # a fragment is at most this wide in x and y [m]
  max_width: 0.3
  # ... and at least this tall [m]
  min_height: 0.5
  # the continuation starts within this xy distance of the fragment's top [m]
  seed_radius: 0.15
  # ... at most this far above the fragment's top [m]
  max_gap: 1.0
  # the continuation grows inside this xy distance of the axis [m]
  radius: 0.4
  # the other cluster's foot is at least this far from the fragment's axis [m]
  min_separation: 1.0
  # smallest continuation [points]
  min_points: 5

# stem splitting of wide clusters (a pole beside a tree, a sign post under a crown): in the
# slice slice_low..slice_high above a cluster's lowest point, xy cells whose points span
# min_span of the slice's height are stem cells; connected stem cells no wider than
# max_stem_width form a stem. A cluster with two or more stems at least min_separation
# apart is split, each point going to the stem nearest along the cluster's points. Raise
# slice_low above the weeds and kerbs at the foot; lower max_stem_width if bushes split off.
stems:
  # split wide clusters that stand on two or more stems
  enabled: true
  # only clusters at least this wide in x or y are looked at [m]
  min_cluster_width: 0.6
  # ... and at least this tall (lower ones' stems are shrubs) [m]
  min_cluster_height: 2.5
  # the slice starts this far above the cluster's lowest point [m]
  slice_low: 0.6
  # the slice ends this far above the cluster's lowest point [m]
  slice_high: 1.6
  # edge of the slice's xy cells [m]
  cell: 0.1
  # a stem cell's points span at least this share of the slice's height [0-1]
  min_span: 0.6
  # a stem is at most this wide in x and y [m]
  max_stem_width: 0.8
  # two stems' centres are at least this far apart [m]
  min_separation: 0.6
  # a stem has at least this many slice points
  min_stem_points: 10

# per-cluster geometry: the local ground is a low percentile of the map's z in a ring
# around the cluster's base (the DoN step removed the ground under it). Lower the
# percentiles on maps with much clutter near the ground, raise them with noise below it.
geometry:
  # cell edge of the local ground grid [m]
  ground_cell: 0.5
  # ground of a cell = this percentile of its points' z [%]
  cell_percentile: 10.0
  # the ground ring starts this far outside the cluster's base [m]
  ring_margin: 0.3
  # width of the ground ring [m] (widened when empty)
  ring_width: 2.0
  # ground of a cluster = this percentile of the ring cells' ground [%]
  ring_percentile: 30.0
  # slice height for the base point and the cross-section diameter [m]
  slice_height: 0.25
  # an object within this distance rising to where a floating cluster starts may hide its foot [m]
  occluder_radius: 8.0

# the rule pole detector (detect --method rules): tall, thin, vertical, standing free on
# the ground. min_height: the paper uses 3 m on campus maps seen from many positions, but
# an HDL-64 scan sees a pole 5-25 m away only up to about 2-2.5 m (it looks at most 2 deg
# up), so 1.5 m is the default that works on single scans and maps alike; raise it to
# 2.5-3 m on dense multi-view maps to drop bollards and sign posts. max_diameter (median
# slice width) and max_clutter (map points standing right around the cluster per cluster
# point) reject people and the vertical edges of buildings, which the DoN keeps too.
rules:
  # smallest height above the local ground [m]
  min_height: 1.5
  # largest horizontal extent [m]
  max_xy_extent: 1.0
  # largest median cross-section (slice width) [m]
  max_diameter: 0.35
  # largest angle of the main axis to vertical [deg]
  max_tilt_deg: 20.0
  # largest gap between the cluster's lowest point and the ground [m]
  max_base_gap: 0.5
  # largest gap when an object next to it (a parked car) may hide its foot [m]
  max_hidden_base_gap: 2.0
  # largest share of map points standing right around the cluster (per cluster point)
  max_clutter: 6.0

# landmark detection: the method, the model, and the filter that picks the clusters the
# forest classifies (the filter should be loose: the forest decides).
detect:
  # forest = classifier (default), rules = the paper's pole rules (one of: forest, rules)
  method: "forest"
  # model file for method forest; empty = the shipped model
  model: ""
  # forest candidates reach at least this height above the ground [m]
  filter_min_height: 1.0
  # forest candidates are at most this wide [m]
  filter_max_xy_extent: 10.0
  # forest candidates start at most this far above the ground [m]
  filter_max_base_gap: 1.5
  # ... or this far when an object next to them may hide their foot [m]
  filter_max_hidden_base_gap: 2.5
  # forest decisions below this score become none [0-1]
  min_score: 0.0
  # weights of the forest's votes before its decision, entries class=weight (e.g. [pole=2]); unlisted classes weigh 1, scores stay unweighted vote fractions
  vote_weights: []
  # forest decisions the pole rules (section rules) turn into pole: off, none (the forest rejects it) or any (also when it says another class) (one of: off, none, any)
  rule_poles: "off"
  # place landmarks on the centre of the circle their stem's points lie on at 0.8-2.2 m (and take its diameter) instead of the mean of their points
  stem_position: true
  # stem position: smallest arc the circle's points cover [deg]
  stem_min_arc_deg: 90.0
  # stem position: widest circle used [m]
  stem_max_diameter: 0.6
  # stem position: largest RMS distance of the circle's points from it [m]
  stem_max_rms: 0.03
  # stem position: largest ratio of the circle's diameter to the cluster's cross-section diameter [-]
  stem_max_width_ratio: 1.5
  # a landmark standing within the fitted stem circle of one with more points is a piece of it (a trunk split into the sides seen from two places), not a landmark
  drop_stem_pieces: true
  # stem pieces: margin around the stem circle [m]
  stem_piece_margin_m: 0.1

# ground truth from per-point semantic labels (landmarker gt-from-labels): pole and sign
# points clustered into poles, trunk points into trees (with their crown for the height).
ground_truth:
  # semantic ids clustered into pole instances
  pole_labels: [80.0, 81.0]
  # semantic ids clustered into tree instances
  trunk_labels: [71.0]
  # semantic id of crowns attached to the trunk below
  crown_label: 70
  # attach crown points to trunks (tree height)
  attach_crowns: true
  # crown points within this of a trunk's axis [m]
  crown_radius: 2.5
  # labelled points closer than this form one instance [m]
  tolerance: 0.5
  # smallest instance [points]
  min_points: 10
  # points of the first pole label a pole instance needs [points]
  min_pole_points: 5
  # keep instances within this xy distance of center [m]; 0 = all
  range: 0.0
  # center of the range [m]
  center: [0.0, 0.0]

# the simulator ('landmarker simulate'): seed, frames, timing and the sensor models. What
# the street looks like is set by the scene file (sim.scene, datasets/street_default.yaml).
# Lower lidar.azimuth_steps or cameras.scale for faster, smaller drives; set the noise
# levels to 0 for exact known-answer data.
sim:
  # seed of the street layout and of all sensor noise
  seed: 1
  # frames to record (LiDAR sweeps = camera images = OXTS samples)
  frames: 50
  # scene file (YAML, see datasets/street_default.yaml); "" = the built-in default street
  scene: ""
  # UTC time of the first sweep start, YYYY-MM-DD HH:MM:SS
  start_time: "2024-06-14 10:00:00"
  # drive number NNNN in the folder name <date>_drive_NNNN_sync
  drive_number: 1
  # LiDAR revolutions per second = camera frame rate [Hz]
  frame_rate: 10.0
  # HDL-64E-like LiDAR: 64 beams from +2 to -24.9 deg, turning while the car moves
  lidar:
    # firings per revolution (4000 = 0.09 deg; a real HDL-64E at 10 Hz gives ~2083); points per scan grow linearly with it
    azimuth_steps: 4000
    # Gaussian range noise along the beam, sigma [m]
    range_noise: 0.02
    # chance that a return is lost (raised further on dark and far surfaces)
    dropout: 0.01
    # chance per beam of a spurious return (label 99)
    outlier_rate: 0.0003
    # maximum range [m]
    max_range: 120.0
    # minimum range [m]
    min_range: 0.9
    # Gaussian noise of the reflectance, sigma
    reflectance_noise: 0.02
    # mean depth a beam enters crowns and bushes before it returns (exponentially distributed; beams that leave the foliage go on to what lies behind); 0 = a solid surface [m]
    foliage_depth: 0.5
  # ray-traced rectified cameras with KITTI's calibration
  cameras:
    # render the colour cameras image_02/03 with instance masks and COCO ground truth
    enabled: true
    # also render the grey cameras image_00/01
    grey: false
    # image size factor (1 = KITTI's 1242x375); P_rect in the calibration is scaled to match
    scale: 1.0
    # zlib compression level of every PNG (higher = smaller and slower)
    png_compression: 1
  # GNSS/INS output
  oxts:
    # GNSS noise added to the written OXTS positions, sigma per axis [m] (0 = exact)
    position_noise: 0.0
    # noise added to the written OXTS roll/pitch/yaw, sigma [rad] (0 = exact)
    angle_noise: 0.0

# labelling ('label'): map landmarks to instance masks in each camera image. A depth buffer
# of the whole map (point splats sized by footprint and surface angle, gaps between scan
# lines filled) decides what is visible. If landmarks bleed through walls or cars, raise
# splat_scale or hole_fill_px; if thin poles behind or between things lose pixels, lower
# splat_scale or hole_fill_px.
# depth_tolerance_* decide how far behind the nearest surface a point may be and still
# count as visible. mask_method hull follows the outline of all the landmark's points (best
# when the map saw it well), points only its visible points; thin tilted parts (branches,
# lamp arms) are drawn as segments rather than hulled: if masks fill the space between
# branches and trunk, lower thin_part_min_elongation; thin_part_radius_m 0 turns it off.
# Points from clusters or the cylinder grow into connected, non-planar map points above
# grow_min_height_m (clusters miss branches); if masks spread into fences or bushes that
# touch a landmark, lower grow_reach_m (0 turns growth off). Weeds at a landmark's foot
# that joined its cluster are cut off within foot_band_m of the base; if a mask's foot is
# still too wide, raise it (0 turns the trim off).
# min_area_px and min_visible_fraction drop tiny or mostly hidden instances.
projection:
  # ignore map points and landmarks further away [m]
  max_range_m: 80.0
  # near plane: ignore points closer in front of the camera [m]
  min_depth_m: 0.5
  # cell side of the culling grid the map is sorted into [m]
  grid_cell_m: 4.0
  # surface one map point stands for (~ point spacing) [m]; 0 = estimate from density
  footprint_m: 0.0
  # voxel of the density estimate: spacing = voxel / sqrt(points in voxel) [m]
  footprint_voxel_m: 0.5
  # lower clamp of estimated footprints [m]
  footprint_min_m: 0.005
  # upper clamp of estimated footprints [m]
  footprint_max_m: 0.4
  # depth-buffer splat side = splat_scale * focal * footprint / depth [-]
  splat_scale: 1.25
  # largest splat side [px]
  max_splat_px: 24
  # fill depth-buffer gaps enclosed by nearer pixels within this distance on both sides (gaps between scan lines); 0 = off [px]
  hole_fill_px: 3
  # occlusion: a point is hidden when something is nearer by more than max(depth_tolerance_m, depth_tolerance_rel * depth) [m]
  depth_tolerance_m: 0.4
  # occlusion: relative depth tolerance (see depth_tolerance_m) [-]
  depth_tolerance_rel: 0.03
  # hull = hull of all projected landmark points minus occluded pixels; points = visible points + morphological closing (one of: hull, points)
  mask_method: "hull"
  # hull method: concave (closing by a disc, holes filled) or convex (one of: concave, convex)
  hull_shape: "concave"
  # side of the square each projected point covers in a mask, in footprints [-]
  point_extent: 0.35
  # landmark points far off the plane through their neighbours within this radius (where these form a surface) are pulled back towards it: takes off the outer shell of range noise that a map of many sweeps holds; 0 = off [m]
  surface_noise_radius_m: 0.0
  # concave hull masks reach this share of the landmark's median gap between rows of points (the scan-line spacing) above each column's topmost point [-]
  top_extension: 0.5
  # COCO top_seen: a landmark's top counts as seen when, from some scan, its highest point lay this far below the LiDAR's highest elevation (estimated from the map) [deg]
  top_seen_margin_deg: 0.4
  # top_seen: ... and this far short of the LiDAR's range [m]
  top_seen_margin_range_m: 2.0
  # hull method: neighbourhood in which a landmark point is judged to lie on a thin part (branch, arm), drawn as segments instead of hulled; 0 = off [m]
  thin_part_radius_m: 0.3
  # thin part: largest spread of the neighbourhood across its main axis [m]
  thin_part_max_spread_m: 0.04
  # thin part: smallest ratio of the spread along the axis to the spread across [-]
  thin_part_min_elongation: 3.0
  # thin part: smallest angle of the axis to vertical (vertical shafts are hulled) [deg]
  thin_part_min_tilt_deg: 20.0
  # thin part: points whose neighbourhood is too small to show a shape are judged again in one this many times wider, and segments link up to that radius (far branches); 1 = off [-]
  thin_part_wide_factor: 1.75
  # concave hull disc diameter in projected point spacings [-]
  concave_edge_factor: 4.0
  # points method closing kernel in projected point spacings [-]
  closing_factor: 2.0
  # smallest morphological kernel [px]
  min_kernel_px: 3
  # largest morphological kernel [px]
  max_kernel_px: 41
  # drop instances with fewer mask pixels [px]
  min_area_px: 40
  # drop instances whose visible share of in-image points is lower [-]
  min_visible_fraction: 0.1
  # drop instances with fewer visible points
  min_visible_points: 5
  # source of each landmark's 3D points: auto (clusters.pcd beside the landmarks, else map labels whose instance id is the landmark id, else cylinder), clusters, labels, cylinder (map points inside the base/height/diameter cylinder) (one of: auto, clusters, labels, cylinder)
  landmark_points: "auto"
  # cylinder rule: margin added to the radius and both ends [m]
  cylinder_margin_m: 0.2
  # clusters: in this band above the base keep only points within the stem's radius (weeds and grass at the foot are not the landmark); 0 = off [m]
  foot_band_m: 0.4
  # clusters: add the map points inside the stem's cylinder above the foot band (DoN keeps only part of a pole)
  stem_fill: true
  # masks include the silhouette of the stem's fitted cylinders (the LiDAR often saw only one side of a pole or trunk)
  stem_silhouette: true
  # the stem's radius is fitted to the points' ranges along the LiDAR's rays where the map has a source channel (range noise makes a thin pole's plain circle fit thin)
  stem_along_rays: true
  # hull masks: points within the stem's radius plus this of its axis are drawn by the stem's silhouette only, not hulled (their range noise widened masks); negative = hull them too [m]
  stem_points_margin_m: 0.05
  # ... only where the stem's silhouette is at least this wide (narrower ones are within a pixel of the fitted radius's error) [px]
  stem_points_min_px: 4.0
  # landmark points from clusters or the cylinder grow into connected map points up to this far (branches, crown edges detect missed); 0 = off [m]
  grow_reach_m: 3.0
  # growth: largest gap between connected map points [m]
  grow_step_m: 0.2
  # growth: ... at least this times the landmark's distance from the nearest LiDAR position of the map's scans (a far landmark's points lie as far apart as the scan lines there: 0.011 = 1.5 line gaps of a 64-line LiDAR; 16 lines: about 0.05); 0 = grow_step_m everywhere [m/m]
  grow_step_per_range: 0.011
  # growth: only into points this high above the landmark's base or the level ground around it, where lower (keeps ground, hedges, cars and weeds out) [m]
  grow_min_height_m: 1.5
  # growth also starts from the fitted stem's surface and passes planar points near it, and takes points up to a radius plus a step off the side of the stem no scan saw (branches leaving the trunk's unseen side)
  grow_from_stem: true
  # distorted cameras: keep points up to this factor x the image corners' normalised radius (and only where the distortion is monotonic) [-]
  distortion_radius_factor: 1.15

# what 'label' writes: COCO mask encoding, YOLO labels, overlays, the class order. Keep
# classes fixed across runs so category ids stay the same; turn overlays off for large
# batches (PNG encoding dominates the run time) and overlay_points on to check calibration.
labels:
  # COCO masks: polygon (portable) or rle (compressed) (one of: polygon, rle)
  mask_format: "polygon"
  # also write Ultralytics YOLO segmentation labels and data.yaml
  yolo: false
  # write overlay PNGs (image + masks + boxes + legend)
  overlays: true
  # overlays also show the projected map coloured by depth (calibration check)
  overlay_points: false
  # opacity of the mask tint in overlays [0-1]
  overlay_alpha: 0.45
  # depth at the far end of the overlay point colours [m]
  overlay_max_depth_m: 50.0
  # zlib level of overlay PNGs [0-9]
  png_compression: 3
  # landmark classes in category order (COCO id = position + 1, YOLO id = position); others found in the landmarks are appended alphabetically
  classes: ["pole", "tree"]
  # camera streams to label; [] = every camera of the drive
  cameras: []

# The shared KITTI raw drive 2011_09_26_drive_0001_sync, opened by the KITTI raw reader (its
# calibration triple, image_00..03, velodyne_points and OXTS). Equivalent to
#   landmarker build-map --input ../shared/data/kitti_raw/2011_09_26/2011_09_26_drive_0001_sync ...
# OXTS exists only for frames 0-4 of this copy: the other frames are reported and skipped.
rig: 1
name: 2011_09_26_drive_0001_sync
dataset:
  kind: kitti_raw
  path: ${LANDMARKER_DATA:-../../../shared/data}/kitti_raw/2011_09_26/2011_09_26_drive_0001_sync

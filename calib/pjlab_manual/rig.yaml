# PJLab SensorsCalibration manual lidar2camera sample: an urban intersection, one LiDAR scan and
# one 1920x1200 centre-camera image. Calibration from ../shared/data/pjlab_manual/:
# center_camera-intrinsic.json (K, distortion k1 k2 p1 p2) and
# top_center_lidar-to-center_camera-extrinsic.json (4x4 lidar -> camera).
# NOTE: the intrinsic json says img_dist_h 1080, but 0.png has 1200 rows. The rig gives the
# true size (1200); with 1080 the loader stops with an error naming the image and both sizes.
# No trajectory: one static frame (identity pose).
rig: 1
name: pjlab_manual_intersection
data_root: ${LANDMARKER_DATA:-../../../shared/data}/pjlab_manual
lidar:
  name: top_center_lidar
  format: pcd
  scans: 0.pcd
  point_time: none
cameras:
  - name: center_camera
    width: 1920
    height: 1200
    K: [2109.75, 0, 949.828,
        0, 2071.72, 576.237,
        0, 0, 1]
    distortion:
      model: radtan
      coeffs: [-0.10814499855041504, 0.1386680006980896, -0.0037975700106471777, -0.004841269925236702]
    cam_from_lidar:
      - [0.0125908, -0.999895, -0.00713773, -0.0322306]
      - [0.0119283, 0.00728786, -0.999902, -0.352079]
      - [0.99985, 0.0125045, 0.0120187, -0.574468]
      - [0, 0, 0, 1]
    time_offset_ns: 0
    images: 0.png

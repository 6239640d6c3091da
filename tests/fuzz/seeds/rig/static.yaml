name: seed
cameras:
  - name: cam0
    width: 64
    height: 48
    K: [50, 0, 32, 0, 50, 24, 0, 0, 1]
    cam_from_lidar: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0]
    images: "images/*.png"
lidar:
  scans: "scans/*.pcd"

# nuScenes sample (scene n015-2018-07-24-11-22-45, sample ca9a282c...): LIDAR_TOP and six cameras.
# Calibration from ../shared/data/nuscenes_sample/calib_extracted_from_pkl.json (mmdetection3d's
# info pkl): K = cam2img, cam_from_lidar = lidar2cam, body_from_lidar = lidar2ego. Timestamps are
# the microseconds in the file names. One sample and no trajectory: a static frame (identity pose),
# so the cameras' 0-43 ms offsets to the LiDAR are not motion-compensated.
rig: 1
name: nuscenes_sample_n015_2018_07_24
data_root: ${LANDMARKER_DATA:-../../../shared/data}/nuscenes_sample
lidar:
  name: LIDAR_TOP
  format: bin                    # *.pcd.bin: float32 x y z intensity ring
  scans: "*__LIDAR_TOP__*.pcd.bin"
  stamp_from_filename: us
  point_time: none
  body_from_lidar:               # lidar2ego (ego = rear axle, x forward, z up)
    - [0.0020332718268036842, 0.9997040629386902, 0.024241721257567406, 0.9437130093574524]
    - [-0.9999805092811584, 0.0021756570786237717, -0.00584863917902112, 0.0]
    - [-0.005899650044739246, -0.02422935888171196, 0.9996890425682068, 1.8402299880981445]
    - [0.0, 0.0, 0.0, 1.0]
  # Renault Zoe around the roof LiDAR (LiDAR frame: x right, y forward, z up), approximate.
  ego_box: [-1.1, 1.1, -2.0, 2.6, -2.2, 0.3]
cameras:
  - name: CAM_FRONT
    width: 1600
    height: 900
    K: [1266.417203046554, 0.0, 816.2670197447984, 0.0, 1266.417203046554, 491.50706579294757, 0.0, 0.0, 1.0]
    distortion: {model: none}
    cam_from_lidar:              # lidar2cam
      - [0.9999702572822571, 0.003407371463254094, 0.0069207423366606236, 0.01687305048108101]
      - [0.006852706428617239, 0.019589632749557495, -0.9997846484184265, -0.32902389764785767]
      - [-0.0035422123037278652, 0.99980229139328, 0.019565701484680176, -0.4292221665382385]
      - [0.0, 0.0, 0.0, 1.0]
    images: "*__CAM_FRONT__*.jpg"
    stamp_from_filename: us
  - name: CAM_FRONT_RIGHT
    width: 1600
    height: 900
    K: [1260.8474446004698, 0.0, 807.968244525554, 0.0, 1260.8474446004698, 495.3344268742088, 0.0, 0.0, 1.0]
    distortion: {model: none}
    cam_from_lidar:              # lidar2cam
      - [0.5515798926353455, -0.833698570728302, -0.026575837284326553, 0.017367525026202202]
      - [-0.010314990766346455, 0.02504088170826435, -0.9996331930160522, -0.33812859654426575]
      - [0.8340582847595215, 0.5516517162322998, 0.005212453659623861, -0.607800304889679]
      - [0.0, 0.0, 0.0, 1.0]
    images: "*__CAM_FRONT_RIGHT__*.jpg"
    stamp_from_filename: us
  - name: CAM_BACK_RIGHT
    width: 1600
    height: 900
    K: [1259.5137405846733, 0.0, 807.2529053838625, 0.0, 1259.5137405846733, 501.19579884916527, 0.0, 0.0, 1.0]
    distortion: {model: none}
    cam_from_lidar:              # lidar2cam
      - [-0.3569853603839874, -0.9334108829498291, -0.03613242506980896, 0.059676870703697205]
      - [-0.005249686539173126, 0.0406852662563324, -0.9991582036018372, -0.27182626724243164]
      - [0.9340952038764954, -0.3564951717853546, -0.019424159079790115, -0.49288931488990784]
      - [0.0, 0.0, 0.0, 1.0]
    images: "*__CAM_BACK_RIGHT__*.jpg"
    stamp_from_filename: us
  - name: CAM_BACK
    width: 1600
    height: 900
    K: [809.2209905677063, 0.0, 829.2196003259838, 0.0, 809.2209905677063, 481.77842384512485, 0.0, 0.0, 1.0]
    distortion: {model: none}
    cam_from_lidar:              # lidar2cam
      - [-0.9999396800994873, 0.004745348822325468, -0.009902726858854294, -0.002994914771988988]
      - [0.009939325973391533, 0.007752242963761091, -0.9999205470085144, -0.2787434756755829]
      - [-0.0046682036481797695, -0.9999586939811707, -0.0077989413402974606, -1.0075254440307617]
      - [0.0, 0.0, 0.0, 1.0]
    images: "*__CAM_BACK__*.jpg"
    stamp_from_filename: us
  - name: CAM_BACK_LEFT
    width: 1600
    height: 900
    K: [1256.7414812095406, 0.0, 792.1125740759628, 0.0, 1256.7414812095406, 492.7757465151356, 0.0, 0.0, 1.0]
    distortion: {model: none}
    cam_from_lidar:              # lidar2cam
      - [-0.3170582354068756, 0.9480797648429871, 0.024875983595848083, -0.23617663979530334]
      - [0.019898653030395508, 0.03287343680858612, -0.9992614388465881, -0.24323907494544983]
      - [-0.9481973052024841, -0.31632906198501587, -0.02928830496966839, -0.43581628799438477]
      - [0.0, 0.0, 0.0, 1.0]
    images: "*__CAM_BACK_LEFT__*.jpg"
    stamp_from_filename: us
  - name: CAM_FRONT_LEFT
    width: 1600
    height: 900
    K: [1272.5979470598488, 0.0, 826.6154927353808, 0.0, 1272.5979470598488, 479.75165386361925, 0.0, 0.0, 1.0]
    distortion: {model: none}
    cam_from_lidar:              # lidar2cam
      - [0.5729948878288269, 0.8192594051361084, 0.022154681384563446, 0.13672702014446259]
      - [0.0027717179618775845, 0.025095149874687195, -0.9996812343597412, -0.3350239396095276]
      - [-0.8195542693138123, 0.5728736519813538, 0.012108637019991875, -0.5106567740440369]
      - [0.0, 0.0, 0.0, 1.0]
    images: "*__CAM_FRONT_LEFT__*.jpg"
    stamp_from_filename: us

# landmarker scene file: what `landmarker simulate --scene FILE` builds.
# The layout is drawn from these ranges with the simulation seed (sim.seed).
# Any subset of keys may be given; the others keep these defaults.

# geodetic origin of the scene's ENU frame (the street start)
origin:
  # WGS84 latitude of the street start [deg]
  latitude: 49.011
  # WGS84 longitude of the street start [deg]
  longitude: 8.417
  # ellipsoidal altitude of the street start [m]
  altitude: 113.0

# street geometry: a gently curved, sloped two-lane street
street:
  # street length along its centreline [m]
  length: 320.0
  # street direction at its start, 0 = east, counter-clockwise [deg]
  heading: 25.0
  # peak curvature of the gentle bends [1/m]
  max_curvature: 0.003
  # length of one left-right bend cycle [m]
  curvature_wavelength: 240.0
  # mean gradient along the street (rise over run)
  slope: 0.015
  # amplitude of a slow elevation wave on top of the slope [m]
  undulation: 0.4
  # width of each of the two driving lanes [m]
  lane_width: 3.3
  # parking strip along each kerb (0 = none) [m]
  parking_width: 2.2
  # cross slope of the road from its crown (0.02 = 2 %)
  camber: 0.02
  # kerb height [m]
  kerb_height: 0.12
  # sidewalk width on each side [m]
  sidewalk_width: 3.6

# buildings lining both sides (facades with recesses and windows)
buildings:
  # fraction of each street side lined by buildings
  coverage: 0.7
  # shortest building facade [m]
  min_length: 12.0
  # longest building facade [m]
  max_length: 32.0
  # lowest building [m]
  min_height: 7.0
  # highest building [m]
  max_height: 19.0
  # deepest front yard behind the sidewalk [m]
  max_setback: 3.0
  # largest step between facade segments (recesses) [m]
  recess_depth: 0.9

# parked cars, bushes, fences and people
clutter:
  # parked cars along both kerbs
  cars: 26
  # bushes in front yards and gaps
  bushes: 30
  # chance that a gap between buildings is closed by a fence
  fence_probability: 0.7
  # chance that a tuft of weeds or grass grows at the foot of a pole or tree
  foot_weeds: 0.6
  # chance that a litter bin hangs on a pole, or a bicycle or low bush stands against it
  pole_clutter: 0.0
  # people standing or walking on the sidewalks
  pedestrians: 0

# pole-like landmarks by kind (ground truth class 'pole')
poles:
  # lamp posts (arm over the road, lamp head)
  lamp_posts: 16
  # sign posts with a plate
  sign_posts: 12
  # traffic-light posts with a signal head
  traffic_lights: 4
  # wooden utility poles with a cross arm
  utility_poles: 6
  # share of poles placed close to a facade or fence
  near_wall_fraction: 0.15
  # share of poles placed next to a tree, inside the reach of its crown
  near_tree_fraction: 0.15

# trees (ground truth class 'tree')
trees:
  # trees (trunk + irregular crown)
  count: 30
  # lowest tree, total height [m]
  min_height: 5.0
  # highest tree, total height [m]
  max_height: 14.0
  # thinnest trunk [m]
  min_trunk_diameter: 0.18
  # thickest trunk [m]
  max_trunk_diameter: 0.6
  # share of trees planted in rows whose crowns touch each other
  row_fraction: 0.4
  # 2-5 thin branches below each tree's crown
  low_branches: true
  # share of trees held by stakes (leaning tripod or upright posts with boards)
  staked_fraction: 0.0

# the ego car's drive along the right lane
drive:
  # distance along the street of the first frame [m]
  start: 30.0
  # mean driving speed [m/s]
  speed: 8.0
  # amplitude of a slow speed change [m/s]
  speed_variation: 0.6
  # amplitude of the lane-keeping sway [m]
  lateral_sway: 0.15

# camera shading
light:
  # sun direction, 0 = east, counter-clockwise [deg]
  sun_azimuth: 140.0
  # sun elevation above the horizon [deg]
  sun_elevation: 45.0
  # share of light that does not come from the sun
  ambient: 0.38

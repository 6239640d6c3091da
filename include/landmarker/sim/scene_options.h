#pragma once
// What a simulated street looks like: the scene description read from a YAML scene file
// (datasets/street_default.yaml holds the defaults below). The layout itself is drawn from
// these ranges with the simulation seed, so one file gives many different streets.
// Loading reuses the configuration system: unknown keys and bad values are errors naming the
// file and the dotted key ("scene.yaml: 'trees.count' must be an integer in [0, 1000]").

#include "landmarker/config/fields.h"

#include <filesystem>
#include <string>
#include <vector>

namespace landmarker::sim {

struct SceneOriginOptions {
  double latitude = 49.0110;   ///< [deg] WGS84 of the scene's ENU origin (street start)
  double longitude = 8.4170;   ///< [deg]
  double altitude = 113.0;     ///< [m] ellipsoidal

  void Visit(FieldVisitor& v) {
    v.Field("latitude", latitude, "WGS84 latitude of the street start [deg]", Bounds{-85, 85});
    v.Field("longitude", longitude, "WGS84 longitude of the street start [deg]", Bounds{-180, 180});
    v.Field("altitude", altitude, "ellipsoidal altitude of the street start [m]",
            Bounds{-500, 9000});
  }
};

struct StreetOptions {
  double length = 320.0;               ///< [m] along the centreline
  double heading = 25.0;               ///< [deg] direction at the start, 0 = east, counter-clockwise
  double max_curvature = 0.003;        ///< [1/m] peak curvature of the sinusoidal bends
  double curvature_wavelength = 240.0; ///< [m]
  double slope = 0.015;                ///< rise over run along the street
  double undulation = 0.4;             ///< [m] amplitude of a slow elevation wave on the slope
  double lane_width = 3.3;             ///< [m] each of the two driving lanes
  double parking_width = 2.2;          ///< [m] parking strip along each kerb
  double camber = 0.02;                ///< cross slope of the road from its crown
  double kerb_height = 0.12;           ///< [m]
  double sidewalk_width = 3.6;         ///< [m]

  void Visit(FieldVisitor& v) {
    v.Field("length", length, "street length along its centreline [m]", Bounds{60, 3000});
    v.Field("heading", heading, "street direction at its start, 0 = east, counter-clockwise [deg]",
            Bounds{-360, 360});
    v.Field("max_curvature", max_curvature, "peak curvature of the gentle bends [1/m]",
            Bounds{0, 0.02});
    v.Field("curvature_wavelength", curvature_wavelength, "length of one left-right bend cycle [m]",
            Bounds{20, 10000});
    v.Field("slope", slope, "mean gradient along the street (rise over run)", Bounds{-0.12, 0.12});
    v.Field("undulation", undulation, "amplitude of a slow elevation wave on top of the slope [m]",
            Bounds{0, 5});
    v.Field("lane_width", lane_width, "width of each of the two driving lanes [m]", Bounds{2.5, 5});
    v.Field("parking_width", parking_width, "parking strip along each kerb (0 = none) [m]",
            Bounds{0, 4});
    v.Field("camber", camber, "cross slope of the road from its crown (0.02 = 2 %)", Bounds{0, 0.06});
    v.Field("kerb_height", kerb_height, "kerb height [m]", Bounds{0, 0.3});
    v.Field("sidewalk_width", sidewalk_width, "sidewalk width on each side [m]", Bounds{1.5, 10});
  }
};

struct BuildingOptions {
  double coverage = 0.7;       ///< fraction of each street side lined by buildings
  double min_length = 12.0;    ///< [m] facade length
  double max_length = 32.0;    ///< [m]
  double min_height = 7.0;     ///< [m]
  double max_height = 19.0;    ///< [m]
  double max_setback = 3.0;    ///< [m] front yard depth behind the sidewalk
  double recess_depth = 0.9;   ///< [m] largest step between facade segments

  void Visit(FieldVisitor& v) {
    v.Field("coverage", coverage, "fraction of each street side lined by buildings", kUnit);
    v.Field("min_length", min_length, "shortest building facade [m]", Bounds{4, 200});
    v.Field("max_length", max_length, "longest building facade [m]", Bounds{4, 200});
    v.Field("min_height", min_height, "lowest building [m]", Bounds{2.5, 100});
    v.Field("max_height", max_height, "highest building [m]", Bounds{2.5, 100});
    v.Field("max_setback", max_setback, "deepest front yard behind the sidewalk [m]", Bounds{0, 20});
    v.Field("recess_depth", recess_depth, "largest step between facade segments (recesses) [m]",
            Bounds{0, 5});
  }
  std::vector<std::string> Check() const;
};

struct ClutterOptions {
  int cars = 26;                 ///< parked cars (both parking strips)
  int bushes = 30;
  double fence_probability = 0.7;  ///< chance that a gap between buildings is fenced
  double foot_weeds = 0.6;         ///< chance that weeds grow at a pole's or tree's foot
  /// Chance that a litter bin hangs on a pole, or a bicycle or a low bush stands against it
  /// (what widens real poles' lower metre); 0 in both shipped streets (the README's "Poles with
  /// clutter": training with it did not help the shipped model).
  double pole_clutter = 0.0;
  /// People standing or walking on the sidewalks (legs, torso, arms, head; some with a bag):
  /// real scans hold them, and a forest that never saw one calls a person a tree. 0 in both
  /// shipped streets (the README's "Young trees and pedestrians").
  int pedestrians = 0;

  void Visit(FieldVisitor& v) {
    v.Field("cars", cars, "parked cars along both kerbs", Bounds{0, 1000});
    v.Field("bushes", bushes, "bushes in front yards and gaps", Bounds{0, 1000});
    v.Field("fence_probability", fence_probability,
            "chance that a gap between buildings is closed by a fence", kUnit);
    v.Field("foot_weeds", foot_weeds,
            "chance that a tuft of weeds or grass grows at the foot of a pole or tree", kUnit);
    v.Field("pole_clutter", pole_clutter,
            "chance that a litter bin hangs on a pole, or a bicycle or low bush stands against it",
            kUnit);
    v.Field("pedestrians", pedestrians, "people standing or walking on the sidewalks",
            Bounds{0, 1000});
  }
};

struct PoleOptions {
  int lamp_posts = 16;       ///< 6-9 m with an arm over the road and a lamp head
  int sign_posts = 12;       ///< 2.3-3.2 m with a plate
  int traffic_lights = 4;    ///< 3.3-4.2 m with a signal head
  int utility_poles = 6;     ///< 8-11 m wooden poles with a cross arm
  double near_wall_fraction = 0.15;  ///< share placed within 0.6 m of a facade or fence
  double near_tree_fraction = 0.15;  ///< share placed under a tree crown

  void Visit(FieldVisitor& v) {
    v.Field("lamp_posts", lamp_posts, "lamp posts (arm over the road, lamp head)", Bounds{0, 1000});
    v.Field("sign_posts", sign_posts, "sign posts with a plate", Bounds{0, 1000});
    v.Field("traffic_lights", traffic_lights, "traffic-light posts with a signal head",
            Bounds{0, 1000});
    v.Field("utility_poles", utility_poles, "wooden utility poles with a cross arm", Bounds{0, 1000});
    v.Field("near_wall_fraction", near_wall_fraction,
            "share of poles placed close to a facade or fence", kUnit);
    v.Field("near_tree_fraction", near_tree_fraction,
            "share of poles placed next to a tree, inside the reach of its crown", kUnit);
  }
};

struct TreeOptions {
  int count = 30;
  double min_height = 5.0;          ///< [m] total height
  double max_height = 14.0;         ///< [m]
  double min_trunk_diameter = 0.18; ///< [m]
  double max_trunk_diameter = 0.6;  ///< [m]
  double row_fraction = 0.4;        ///< share planted in rows with touching crowns
  bool low_branches = true;         ///< 2-5 thin branches below each crown
  /// Share of trees held by stakes (a tripod of leaning poles or upright posts with cross
  /// boards), as young street trees are; 0 in the default street, raised for training drives.
  double staked_fraction = 0.0;

  void Visit(FieldVisitor& v) {
    v.Field("count", count, "trees (trunk + irregular crown)", Bounds{0, 1000});
    v.Field("min_height", min_height, "lowest tree, total height [m]", Bounds{2, 40});
    v.Field("max_height", max_height, "highest tree, total height [m]", Bounds{2, 40});
    v.Field("min_trunk_diameter", min_trunk_diameter, "thinnest trunk [m]", Bounds{0.05, 2});
    v.Field("max_trunk_diameter", max_trunk_diameter, "thickest trunk [m]", Bounds{0.05, 2});
    v.Field("row_fraction", row_fraction,
            "share of trees planted in rows whose crowns touch each other", kUnit);
    v.Field("low_branches", low_branches, "2-5 thin branches below each tree's crown");
    v.Field("staked_fraction", staked_fraction,
            "share of trees held by stakes (leaning tripod or upright posts with boards)", kUnit);
  }
  std::vector<std::string> Check() const;
};

struct DriveOptions {
  double start = 30.0;            ///< [m] along the street where frame 0 is
  double speed = 8.0;             ///< [m/s] mean speed
  double speed_variation = 0.6;   ///< [m/s] amplitude of a slow speed change
  double lateral_sway = 0.15;     ///< [m] amplitude of the lane-keeping sway

  void Visit(FieldVisitor& v) {
    v.Field("start", start, "distance along the street of the first frame [m]", Bounds{0, 3000});
    v.Field("speed", speed, "mean driving speed [m/s]", Bounds{0, 40});
    v.Field("speed_variation", speed_variation, "amplitude of a slow speed change [m/s]",
            Bounds{0, 10});
    v.Field("lateral_sway", lateral_sway, "amplitude of the lane-keeping sway [m]", Bounds{0, 1});
  }
};

struct LightOptions {
  double sun_azimuth = 140.0;   ///< [deg] 0 = east, counter-clockwise
  double sun_elevation = 45.0;  ///< [deg]
  double ambient = 0.38;        ///< share of light that is not direct sun

  void Visit(FieldVisitor& v) {
    v.Field("sun_azimuth", sun_azimuth, "sun direction, 0 = east, counter-clockwise [deg]",
            Bounds{-360, 360});
    v.Field("sun_elevation", sun_elevation, "sun elevation above the horizon [deg]",
            Bounds{5, 90});
    v.Field("ambient", ambient, "share of light that does not come from the sun", kUnit);
  }
};

/// The whole scene file.
struct SceneOptions {
  SceneOriginOptions origin;
  StreetOptions street;
  BuildingOptions buildings;
  ClutterOptions clutter;
  PoleOptions poles;
  TreeOptions trees;
  DriveOptions drive;
  LightOptions light;

  void Visit(FieldVisitor& v) {
    v.Section("origin", "geodetic origin of the scene's ENU frame (the street start)",
              [&](FieldVisitor& s) { origin.Visit(s); });
    v.Section("street", "street geometry: a gently curved, sloped two-lane street",
              [&](FieldVisitor& s) { street.Visit(s); });
    v.Section("buildings", "buildings lining both sides (facades with recesses and windows)",
              [&](FieldVisitor& s) { buildings.Visit(s); });
    v.Section("clutter", "parked cars, bushes, fences and people",
              [&](FieldVisitor& s) { clutter.Visit(s); });
    v.Section("poles", "pole-like landmarks by kind (ground truth class 'pole')",
              [&](FieldVisitor& s) { poles.Visit(s); });
    v.Section("trees", "trees (ground truth class 'tree')", [&](FieldVisitor& s) { trees.Visit(s); });
    v.Section("drive", "the ego car's drive along the right lane",
              [&](FieldVisitor& s) { drive.Visit(s); });
    v.Section("light", "camera shading", [&](FieldVisitor& s) { light.Visit(s); });
  }
  /// Range violations and cross-field rules ("trees.min_height: ... exceeds ..."); empty if valid.
  std::vector<std::string> Check();
};

/// Reads a scene file on top of the defaults; throws Error(kConfig) naming the file and key.
SceneOptions LoadSceneOptions(const std::filesystem::path& path);
/// Parses scene YAML text; `source` names it in errors.
SceneOptions ParseSceneOptions(const std::string& yaml_text, const std::string& source);
/// The scene as YAML (with doc comments when `comments`), loadable by LoadSceneOptions.
std::string SceneOptionsToYaml(SceneOptions& options, bool comments);

}  // namespace landmarker::sim

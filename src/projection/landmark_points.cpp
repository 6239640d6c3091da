#include "landmarker/projection/landmark_points.h"

#include "landmarker/core/error.h"
#include "landmarker/core/log.h"
#include "landmarker/projection/surface_noise.h"
#include "landmark_growth.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <tuple>
#include <utility>

namespace landmarker {
namespace {

// The ground band: just above the base only points within the bare radius belong to the
// landmark (the margin would take in the ground around its foot).
constexpr double kGroundBand = 0.25;  // [m]
constexpr double kGroundMargin = 0.02;  // [m]

struct Cylinder {
  Eigen::Vector2d axis;
  double radius2;
  double z_lo, z_hi;
  double ground_z = -1e300;     // below this, radius2_ground applies
  double ground_radius2 = 0.0;
  bool Contains(const Eigen::Vector3f& p) const {
    const double dx = p.x() - axis.x(), dy = p.y() - axis.y();
    const double r2 = dx * dx + dy * dy;
    if (p.z() < z_lo || p.z() > z_hi || r2 > radius2) return false;
    return p.z() >= ground_z || r2 <= ground_radius2;
  }
  Eigen::Vector3f lo() const {
    const double r = std::sqrt(radius2);
    return Eigen::Vector3d(axis.x() - r, axis.y() - r, z_lo).cast<float>();
  }
  Eigen::Vector3f hi() const {
    const double r = std::sqrt(radius2);
    return Eigen::Vector3d(axis.x() + r, axis.y() + r, z_hi).cast<float>();
  }
};

Cylinder CylinderOf(const Landmark& l, double margin) {
  const double bare = std::max(0.5 * l.diameter, 0.05);
  const double radius = bare + margin;
  const double height = std::max(l.height, 0.5);
  Cylinder c{l.base.head<2>(), radius * radius, l.base.z() - margin, l.base.z() + height + margin};
  c.ground_z = l.base.z() + kGroundBand;
  c.ground_radius2 = (bare + kGroundMargin) * (bare + kGroundMargin);
  return c;
}

bool BoxesOverlap(const Eigen::Vector3f& alo, const Eigen::Vector3f& ahi, const Eigen::Vector3f& blo,
                  const Eigen::Vector3f& bhi) {
  return (alo.array() <= bhi.array()).all() && (blo.array() <= ahi.array()).all();
}

void FinishBounds(LandmarkCloud& cloud) {
  if (cloud.points.empty()) return;
  cloud.lo = cloud.hi = cloud.points[0];
  for (const auto& p : cloud.points) {
    cloud.lo = cloud.lo.cwiseMin(p);
    cloud.hi = cloud.hi.cwiseMax(p);
  }
}

LandmarkCloud FromCylinder(const Landmark& l, const MapIndex& index, double margin) {
  LandmarkCloud cloud;
  cloud.source = "cylinder";
  const Cylinder c = CylinderOf(l, margin);
  const Eigen::Vector3f lo = c.lo(), hi = c.hi();
  for (const MapCell& cell : index.cells) {
    if (!BoxesOverlap(cell.lo, cell.hi, lo, hi)) continue;
    for (std::uint32_t i = cell.begin; i < cell.end; ++i) {
      if (!c.Contains(index.points[i])) continue;
      cloud.points.push_back(index.points[i]);
      cloud.footprint.push_back(index.footprint[i]);
      cloud.normal.push_back(index.normal[i]);
    }
  }
  FinishBounds(cloud);
  return cloud;
}

const ExtraChannel* FindChannel(const PointCloud& cloud, const std::string& name) {
  for (const auto& e : cloud.extra) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

// The stem of a cluster landmark (foot trim and stem fill): sampled in the kStemSample metres
// above the foot band; with fewer than kMinStemPoints points there it is not measured and the
// cluster is left as it is. Its radius is the kStemQuantile quantile of the sample's distances
// to their median xy, plus kStemMargin (range noise).
constexpr double kStemSample = 1.0;  // [m]
constexpr std::size_t kMinStemPoints = 8;
constexpr double kStemQuantile = 0.95;
constexpr double kStemMargin = 0.05;  // [m]

double QuantileInPlace(std::vector<double>& v, double q) {
  const auto n = static_cast<std::ptrdiff_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + n, v.end());
  return v[static_cast<std::size_t>(n)];
}

struct Stem {
  Eigen::Vector2d axis;
  double radius;
};

// The landmark's stem on its cluster, sampled in the kStemSample metres above the foot band
// (the base's xy is the cluster's centroid, which a crown or a sign board may pull off the stem);
// none with fewer than kMinStemPoints points there.
std::optional<Stem> MeasureStem(const LandmarkCloud& cloud, double foot_top) {
  std::vector<double> xs, ys;
  for (const auto& p : cloud.points) {
    if (p.z() >= foot_top && p.z() < foot_top + kStemSample) {
      xs.push_back(p.x());
      ys.push_back(p.y());
    }
  }
  if (xs.size() < kMinStemPoints) return std::nullopt;
  std::vector<double> sorted_x = xs, sorted_y = ys;
  const Eigen::Vector2d axis(QuantileInPlace(sorted_x, 0.5), QuantileInPlace(sorted_y, 0.5));
  std::vector<double> radii(xs.size());
  for (std::size_t i = 0; i < xs.size(); ++i) {
    radii[i] = (Eigen::Vector2d(xs[i], ys[i]) - axis).norm();
  }
  return Stem{axis, QuantileInPlace(radii, kStemQuantile) + kStemMargin};
}

// Grass, weeds and litter at a landmark's foot are not planar, so DoN keeps them, and they touch
// the stem, so they join its cluster; their hull widens the whole lower mask. In the foot band
// only points within the stem's radius of its axis stay.
void TrimFoot(LandmarkCloud& cloud, const Stem& stem, double foot_top) {
  std::size_t kept = 0;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    const Eigen::Vector3f& p = cloud.points[i];
    const bool in_foot = p.z() < foot_top;
    if (in_foot && (Eigen::Vector2d(p.x(), p.y()) - stem.axis).norm() > stem.radius) continue;
    cloud.points[kept] = p;
    cloud.footprint[kept] = cloud.footprint[i];
    cloud.normal[kept] = cloud.normal[i];
    ++kept;
  }
  cloud.points.resize(kept);
  cloud.footprint.resize(kept);
  cloud.normal.resize(kept);
}

// DoN drops parts of a stem (a pole seen from one side is much the same line at both radii, so
// only some of its points pass), which leaves holes in its mask below where growth starts. The
// map points inside the stem's cylinder from `z_lo` (the top of the foot band: weeds touching the
// stem reach into its cylinder) to the cloud's top are added.
void FillStem(LandmarkCloud& cloud, const Stem& stem, const MapIndex& index, double z_lo) {
  float top = -std::numeric_limits<float>::infinity();
  std::set<std::tuple<float, float, float>> have;
  for (const auto& p : cloud.points) {
    top = std::max(top, p.z());
    have.emplace(p.x(), p.y(), p.z());
  }
  const Cylinder c{stem.axis, stem.radius * stem.radius, z_lo, top};
  const Eigen::Vector3f lo = c.lo(), hi = c.hi();
  for (const MapCell& cell : index.cells) {
    if (!BoxesOverlap(cell.lo, cell.hi, lo, hi)) continue;
    for (std::uint32_t i = cell.begin; i < cell.end; ++i) {
      const Eigen::Vector3f& p = index.points[i];
      if (!c.Contains(p) || have.count({p.x(), p.y(), p.z()})) continue;
      cloud.points.push_back(p);
      cloud.footprint.push_back(index.footprint[i]);
      cloud.normal.push_back(index.normal[i]);
    }
  }
}

// Landmark clouds by the `cluster` channel of detect's clusters cloud.
std::vector<LandmarkCloud> FromClusters(const std::vector<Landmark>& landmarks,
                                        const PointCloud& clusters, const Eigen::Vector3d& shift,
                                        const ProjectionOptions& options,
                                        std::vector<std::optional<Stem>>* stems) {
  const ExtraChannel* channel = FindChannel(clusters, "cluster");
  if (!channel) throw InputError("clusters cloud", "has no 'cluster' channel");
  std::map<int, std::vector<std::size_t>> members;
  for (std::size_t i = 0; i < clusters.size(); ++i) {
    const float v = channel->values[i];
    if (std::isfinite(v)) members[static_cast<int>(std::lround(v))].push_back(i);
  }
  const Eigen::Vector3f shift_f = shift.cast<float>();
  std::vector<LandmarkCloud> clouds(landmarks.size());
  stems->assign(landmarks.size(), std::nullopt);
  for (std::size_t k = 0; k < landmarks.size(); ++k) {
    clouds[k].source = "clusters";
    const auto it = members.find(landmarks[k].cluster_id);
    if (landmarks[k].cluster_id < 0 || it == members.end()) continue;
    for (std::size_t i : it->second) clouds[k].points.push_back(clusters.points[i] + shift_f);
    SurfaceEstimate surface = EstimateSurfaces(clouds[k].points, options);
    clouds[k].footprint = std::move(surface.footprint);
    clouds[k].normal = std::move(surface.normal);
    const double base_z = landmarks[k].base.z();
    const double foot_top = base_z + options.foot_band_m;
    const std::optional<Stem> stem = MeasureStem(clouds[k], foot_top);
    if (stem && options.foot_band_m > 0.0) TrimFoot(clouds[k], *stem, foot_top);
    (*stems)[k] = stem;
    FinishBounds(clouds[k]);
  }
  return clouds;
}

// Landmark clouds by the instance id in the map's labels; points further than `reach` from the
// landmark's cylinder are ignored (an id that happens to match far away is not the landmark).
std::vector<LandmarkCloud> FromLabels(const std::vector<Landmark>& landmarks, const PointCloud& map,
                                      const MapIndex& index, double reach) {
  std::map<int, std::size_t> by_id;
  for (std::size_t k = 0; k < landmarks.size(); ++k) by_id[landmarks[k].id] = k;
  std::vector<Cylinder> near(landmarks.size());
  for (std::size_t k = 0; k < landmarks.size(); ++k) near[k] = CylinderOf(landmarks[k], reach);
  std::vector<LandmarkCloud> clouds(landmarks.size());
  for (auto& c : clouds) c.source = "labels";
  for (std::size_t j = 0; j < index.size(); ++j) {
    const int instance = static_cast<int>(map.label[index.map_index[j]] >> 16);
    if (instance == 0) continue;
    const auto it = by_id.find(instance);
    if (it == by_id.end() || !near[it->second].Contains(index.points[j])) continue;
    clouds[it->second].points.push_back(index.points[j]);
    clouds[it->second].footprint.push_back(index.footprint[j]);
    clouds[it->second].normal.push_back(index.normal[j]);
  }
  for (auto& c : clouds) FinishBounds(c);
  return clouds;
}

// The points outside [begin, end).
std::vector<Eigen::Vector3f> WithoutRange(const std::vector<Eigen::Vector3f>& points, std::size_t begin,
                                          std::size_t end) {
  std::vector<Eigen::Vector3f> out(points.begin(), points.begin() + static_cast<std::ptrdiff_t>(begin));
  out.insert(out.end(), points.begin() + static_cast<std::ptrdiff_t>(end), points.end());
  return out;
}

// Per point of `points`, where the LiDAR stood when it measured the map point at the same
// place, for the points in the stem circle's band (StemBandOf); NaN for the others and
// where the map does not tell. Empty when the map has no source channel (or one that is not
// parallel to its points).
std::vector<Eigen::Vector3f> BandOrigins(const std::vector<Eigen::Vector3f>& points, const MapIndex& index,
                                         const PointCloud& map,
                                         const std::vector<Eigen::Vector3d>& by_index) {
  constexpr float kSamePoint = 1e-3f;  // [m]: landmark points are copies of map points
  if (map.source.size() != map.size() || by_index.empty() || points.empty()) return {};
  const StemBand band = StemBandOf(points);
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity());
  Eigen::Vector3f hi = -lo;
  for (const std::size_t i : band.indices) {
    lo = lo.cwiseMin(points[i]);
    hi = hi.cwiseMax(points[i]);
  }
  std::vector<Eigen::Vector3f> origins(points.size(), Eigen::Vector3f::Constant(std::nanf("")));
  if (band.indices.empty()) return origins;
  lo.array() -= kSamePoint;
  hi.array() += kSamePoint;
  // The map points in the band's box, by x.
  std::vector<std::pair<float, std::uint32_t>> near;  // (x, position in index.points)
  for (const MapCell& cell : index.cells) {
    if ((cell.lo.array() > hi.array()).any() || (cell.hi.array() < lo.array()).any()) continue;
    for (std::uint32_t j = cell.begin; j < cell.end; ++j) {
      const Eigen::Vector3f& q = index.points[j];
      if ((q.array() >= lo.array()).all() && (q.array() <= hi.array()).all()) near.emplace_back(q.x(), j);
    }
  }
  std::sort(near.begin(), near.end());
  for (const std::size_t i : band.indices) {
    const Eigen::Vector3f& p = points[i];
    auto it = std::lower_bound(near.begin(), near.end(), std::make_pair(p.x() - kSamePoint, std::uint32_t{0}));
    float best = kSamePoint * kSamePoint;
    std::int64_t found = -1;
    for (; it != near.end() && it->first <= p.x() + kSamePoint; ++it) {
      const float d2 = (index.points[it->second] - p).squaredNorm();
      if (d2 <= best) {
        best = d2;
        found = it->second;
      }
    }
    if (found < 0) continue;
    const std::uint32_t scan = map.source[index.map_index[static_cast<std::size_t>(found)]];
    if (scan < by_index.size() && by_index[scan].allFinite()) origins[i] = by_index[scan].cast<float>();
  }
  return origins;
}

std::size_t CountNonEmpty(const std::vector<LandmarkCloud>& clouds) {
  return static_cast<std::size_t>(
      std::count_if(clouds.begin(), clouds.end(), [](const LandmarkCloud& c) { return !c.points.empty(); }));
}

}  // namespace

LandmarkScene BuildLandmarkScene(const LandmarkSet& set, const PointCloud& map,
                                 const MapIndex& index, const PointCloud* clusters,
                                 const ProjectionOptions& options,
                                 const std::vector<Eigen::Vector3d>& scan_positions,
                                 const std::vector<Eigen::Vector3d>& scan_positions_by_index) {
  LandmarkScene scene;
  // Landmark coordinates: map frame = local + map_offset; the cloud's local = map - origin.
  const Eigen::Vector3d to_cloud = set.map_offset - map.origin;
  for (Landmark l : set.landmarks) {
    l.centroid += to_cloud;
    l.base += to_cloud;
    scene.landmarks.push_back(l);
  }
  const std::string& rule = options.landmark_points;
  if (rule == "clusters" && !clusters) {
    throw ConfigError("projection.landmark_points = clusters, but there is no clusters.pcd beside "
                      "the landmarks file");
  }
  if (rule == "labels" && !map.has_label()) {
    throw ConfigError("projection.landmark_points = labels, but the map has no label channel");
  }

  std::vector<LandmarkCloud> clouds;
  std::vector<std::optional<Stem>> stems;  // of cluster landmarks
  if (clusters && (rule == "auto" || rule == "clusters")) {
    clouds = FromClusters(scene.landmarks, *clusters, clusters->origin - map.origin, options, &stems);
    scene.source = "clusters";
  } else if (map.has_label() && (rule == "auto" || rule == "labels")) {
    // Labels near the landmark: the landmark's cylinder grown by 2 m (the labelled object may be
    // wider than the recorded diameter, e.g. a tree crown around its trunk).
    clouds = FromLabels(scene.landmarks, map, index, options.cylinder_margin_m + 2.0);
    const std::size_t matched = CountNonEmpty(clouds);
    if (rule == "labels" || 2 * matched >= scene.landmarks.size()) {
      scene.source = "labels";
    } else {
      LogInfo("map labels match only {} of {} landmark ids: using the cylinder rule", matched,
              scene.landmarks.size());
      clouds.clear();
    }
  }
  if (clouds.empty()) {
    clouds.resize(scene.landmarks.size());
    scene.source = "cylinder";
  }
  for (std::size_t k = 0; k < scene.landmarks.size(); ++k) {
    if (!clouds[k].points.empty()) continue;
    clouds[k] = FromCylinder(scene.landmarks[k], index, options.cylinder_margin_m);
    if (scene.source != "cylinder") ++scene.fallbacks;
  }
  GrowthOptions growth;
  growth.reach_m = options.grow_reach_m;
  growth.step_m = options.grow_step_m;
  growth.step_per_range = options.grow_step_per_range;
  growth.min_height_m = options.grow_min_height_m;
  growth.from_stem = options.grow_from_stem;
  // Points [own, grown_end) of each cloud are the grown ones (stem fill appends after them).
  std::vector<std::size_t> own(clouds.size()), grown_end(clouds.size());
  for (std::size_t k = 0; k < clouds.size(); ++k) own[k] = clouds[k].points.size();
  GrowLandmarkClouds(clouds, scene.landmarks, index, growth, scan_positions);
  for (std::size_t k = 0; k < clouds.size(); ++k) grown_end[k] = clouds[k].points.size();
  // After growth: the stem's extra points must not let a pole grow into a tree beside it.
  for (std::size_t k = 0; options.stem_fill && k < stems.size(); ++k) {
    if (!stems[k] || clouds[k].source != "clusters") continue;
    FillStem(clouds[k], *stems[k], index, scene.landmarks[k].base.z() + options.foot_band_m);
    FinishBounds(clouds[k]);
  }
  ThinPartOptions thin;
  thin.radius_m = options.mask_method == "hull" ? options.thin_part_radius_m : 0.0;  // hulls only
  thin.max_spread_m = options.thin_part_max_spread_m;
  thin.min_elongation = options.thin_part_min_elongation;
  thin.min_tilt_deg = options.thin_part_min_tilt_deg;
  thin.wide_factor = options.thin_part_wide_factor;
  SurfaceNoiseOptions noise;
  noise.radius_m = options.surface_noise_radius_m;
  std::vector<std::ptrdiff_t> with_rays(clouds.size(), 0);  // stem band points with their ray
#pragma omp parallel for schedule(dynamic, 1)
  for (std::size_t k = 0; k < clouds.size(); ++k) {
    // Thin parts are judged on the points as measured: the noise shell comes off the surfaces
    // afterwards, and a thinner spread must not make a sparse far object a thin part.
    clouds[k].thin = FindThinParts(clouds[k].points, thin);
    if (noise.radius_m > 0.0) {
      clouds[k].points = SmoothSurfaceNoise(clouds[k].points, noise).points;
      FinishBounds(clouds[k]);
    }
    if (options.stem_silhouette) {
      // Fitted without the grown points: growth takes branches and crown edges, not the stem,
      // and a few of them beside it could end the fitted stem early (KITTI tree #15).
      const std::vector<Eigen::Vector3f> fit = WithoutRange(clouds[k].points, own[k], grown_end[k]);
      const std::vector<Eigen::Vector3f> origins =
          options.stem_along_rays ? BandOrigins(fit, index, map, scan_positions_by_index)
                                  : std::vector<Eigen::Vector3f>{};
      with_rays[k] = std::count_if(origins.begin(), origins.end(),
                                   [](const Eigen::Vector3f& o) { return o.allFinite(); });
      clouds[k].stem = FitStemModel(fit, {}, origins);
      if (options.stem_points_margin_m >= 0.0 && !clouds[k].stem.empty()) {
        clouds[k].stem_section = StemSectionOf(clouds[k].stem, clouds[k].points, options.stem_points_margin_m);
      }
    }
  }
  scene.clouds = std::move(clouds);
  LogDebug("stem fit along the rays: {} band points of {} landmarks with the scan they came from",
           std::accumulate(with_rays.begin(), with_rays.end(), std::ptrdiff_t{0}),
           std::count_if(with_rays.begin(), with_rays.end(), [](std::ptrdiff_t n) { return n > 0; }));
  if (scene.fallbacks > 0) {
    LogWarn("{} of {} landmarks had no {} points and use the cylinder rule", scene.fallbacks,
            scene.landmarks.size(), scene.source);
  }
  return scene;
}

}  // namespace landmarker

#pragma once
// Surface normals by radius search: the eigenvector of the smallest eigenvalue of the covariance
// of all points within `radius` (the point itself included), flipped towards a viewpoint, as
// pcl::NormalEstimation does, but on a sorted two-level voxel grid holding per-voxel moment sums:
// voxels entirely inside the search sphere are added whole, only voxels crossed by the sphere are
// looked at point by point (or, in approximate mode, taken whole when their centroid is inside).
// Cost grows with the sphere's surface, not its volume, which is what makes 2 m radii cheap.

#include <Eigen/Core>

#include <vector>

namespace landmarker {

struct NormalOptions {
  /// Search radius [m].
  double radius = 0.2;
  /// Normals are flipped so that (viewpoint - point) . normal >= 0 [m, same frame as the points].
  Eigen::Vector3d viewpoint = Eigen::Vector3d::Zero();
  /// Take voxels crossed by the sphere whole when their centroid is inside it (voxel edge =
  /// radius / 8): faster, and the normal differs from the exact one only by the few points of
  /// those voxels on the wrong side of the sphere.
  bool approximate = false;
  /// Voxel edge = radius / cells_per_radius; 0 picks the measured best (2 exact, 8 approximate).
  int cells_per_radius = 0;
};

/// One unit normal per input point; NaN where fewer than 3 points lie within the radius or the
/// neighbourhood has no spread. Parallel (OpenMP), deterministic, duplicates counted with their
/// multiplicity (as PCL does) but processed once.
std::vector<Eigen::Vector3f> EstimateNormals(const std::vector<Eigen::Vector3f>& points,
                                             const NormalOptions& options = {});

/// Normals plus the shape of the same neighbourhoods, for stages that must tell a line from a
/// surface (a line has no defined normal).
struct NormalsAndShape {
  std::vector<Eigen::Vector3f> normals;
  /// (l1 - l2) / l1 of the neighbourhood's covariance eigenvalues l1 >= l2 >= l3: 1 for points
  /// on a line, 0 for a plane or a blob; 0 where the normal is undefined.
  std::vector<float> linearity;
  /// |z| of the unit principal axis (eigenvector of l1): 1 = vertical line; 0 where undefined.
  std::vector<float> axis_vertical;
};

/// EstimateNormals with the neighbourhood shape; the normals are identical to EstimateNormals'.
NormalsAndShape EstimateNormalsAndShape(const std::vector<Eigen::Vector3f>& points,
                                        const NormalOptions& options = {});

}  // namespace landmarker

#pragma once
// PCL as the reference answer (small_gicp's testing idea): the same inputs through PCL 1.13's
// NormalEstimation, DifferenceOfNormalsEstimation, StatisticalOutlierRemoval and
// EuclideanClusterExtraction.

#include <Eigen/Core>
#include <pcl/features/don.h>
#include <pcl/common/io.h>
#include <pcl/features/normal_3d_omp.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <vector>

namespace landmarker::test {

inline pcl::PointCloud<pcl::PointXYZ>::Ptr ToPcl(const std::vector<Eigen::Vector3f>& points) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) (*cloud)[i].getVector3fMap() = points[i];
  return cloud;
}

inline std::vector<Eigen::Vector3f> PclNormals(const std::vector<Eigen::Vector3f>& points,
                                               double radius, const Eigen::Vector3f& viewpoint) {
  auto cloud = ToPcl(points);
  pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::Normal> ne(2);
  ne.setInputCloud(cloud);
  ne.setSearchMethod(pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>(false)));
  ne.setRadiusSearch(radius);
  ne.setViewPoint(viewpoint.x(), viewpoint.y(), viewpoint.z());
  pcl::PointCloud<pcl::Normal> normals;
  ne.compute(normals);
  std::vector<Eigen::Vector3f> out(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) out[i] = normals[i].getNormalVector3fMap();
  return out;
}

/// PCL's |DoN| (its DifferenceOfNormalsEstimation, NaN normals -> 0).
inline std::vector<float> PclDon(const std::vector<Eigen::Vector3f>& points, double r_small,
                                 double r_large, const Eigen::Vector3f& viewpoint) {
  auto cloud = ToPcl(points);
  auto to_cloud = [&](const std::vector<Eigen::Vector3f>& n) {
    pcl::PointCloud<pcl::PointNormal>::Ptr out(new pcl::PointCloud<pcl::PointNormal>);
    out->resize(n.size());
    for (std::size_t i = 0; i < n.size(); ++i) {
      (*out)[i].getVector3fMap() = points[i];
      (*out)[i].getNormalVector3fMap() = n[i];
    }
    return out;
  };
  auto small = to_cloud(PclNormals(points, r_small, viewpoint));
  auto large = to_cloud(PclNormals(points, r_large, viewpoint));
  pcl::DifferenceOfNormalsEstimation<pcl::PointXYZ, pcl::PointNormal, pcl::PointNormal> don;
  don.setInputCloud(cloud);
  don.setNormalScaleSmall(small);
  don.setNormalScaleLarge(large);
  pcl::PointCloud<pcl::PointNormal> result;
  pcl::copyPointCloud(*cloud, result);  // computeFeature writes into an output of input size
  if (!don.initCompute()) return {};
  don.computeFeature(result);
  std::vector<float> magnitude(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) magnitude[i] = result[i].curvature;
  return magnitude;
}

inline std::vector<int> PclOutlierInliers(const std::vector<Eigen::Vector3f>& points, int k,
                                          double s) {
  pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor;
  sor.setInputCloud(ToPcl(points));
  sor.setMeanK(k);
  sor.setStddevMulThresh(s);
  pcl::Indices kept;
  sor.filter(kept);
  return {kept.begin(), kept.end()};
}

inline std::vector<std::vector<int>> PclClusters(const std::vector<Eigen::Vector3f>& points,
                                                 double tolerance, int min_size, int max_size) {
  auto cloud = ToPcl(points);
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  tree->setInputCloud(cloud);
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
  ec.setClusterTolerance(tolerance);
  ec.setMinClusterSize(min_size);
  ec.setMaxClusterSize(max_size);
  ec.setSearchMethod(tree);
  ec.setInputCloud(cloud);
  std::vector<pcl::PointIndices> found;
  ec.extract(found);
  std::vector<std::vector<int>> out;
  for (const auto& c : found) out.emplace_back(c.indices.begin(), c.indices.end());
  return out;
}

}  // namespace landmarker::test

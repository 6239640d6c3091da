#include "landmarker/dataset/camera.h"

namespace landmarker {

std::optional<Eigen::Vector2d> CameraModel::Project(const Eigen::Vector3d& p, double min_depth) const {
  if (p.z() <= min_depth) return std::nullopt;
  double x = p.x() / p.z();
  double y = p.y() / p.z();
  if (!distortion.empty()) {
    const double k1 = distortion.size() > 0 ? distortion[0] : 0.0;
    const double k2 = distortion.size() > 1 ? distortion[1] : 0.0;
    const double p1 = distortion.size() > 2 ? distortion[2] : 0.0;
    const double p2 = distortion.size() > 3 ? distortion[3] : 0.0;
    const double k3 = distortion.size() > 4 ? distortion[4] : 0.0;
    const double r2 = x * x + y * y;
    const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const double xd = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x);
    const double yd = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y;
    x = xd;
    y = yd;
  }
  return Eigen::Vector2d(K(0, 0) * x + K(0, 1) * y + K(0, 2), K(1, 1) * y + K(1, 2));
}

void DecomposeRectifiedProjection(const Eigen::Matrix<double, 3, 4>& P, Eigen::Matrix3d& K,
                                  Eigen::Vector3d& t) {
  K = P.leftCols<3>();
  t = K.inverse() * P.col(3);
}

}  // namespace landmarker

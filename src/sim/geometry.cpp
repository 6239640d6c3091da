#include "landmarker/sim/geometry.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>

namespace landmarker::sim {
namespace {

// Barycentric slack so that rays hitting a shared mesh edge never slip between two triangles.
constexpr double kEdgeSlack = 1e-9;

double IntersectTriangle(const Shape& s, const Ray& ray, double t_min, double t_max) {
  const Eigen::Vector3d e1 = s.p1 - s.p0;
  const Eigen::Vector3d e2 = s.p2 - s.p0;
  const Eigen::Vector3d pvec = ray.direction.cross(e2);
  const double det = e1.dot(pvec);
  if (std::abs(det) < 1e-14) return kNoHit;
  const double inv = 1.0 / det;
  const Eigen::Vector3d tvec = ray.origin - s.p0;
  const double u = tvec.dot(pvec) * inv;
  if (u < -kEdgeSlack || u > 1.0 + kEdgeSlack) return kNoHit;
  const Eigen::Vector3d qvec = tvec.cross(e1);
  const double v = ray.direction.dot(qvec) * inv;
  if (v < -kEdgeSlack || u + v > 1.0 + kEdgeSlack) return kNoHit;
  const double t = e2.dot(qvec) * inv;
  return t > t_min && t < t_max ? t : kNoHit;
}

double IntersectBox(const Shape& s, const Ray& ray, double t_min, double t_max) {
  const Eigen::Vector3d o = s.rotation.transpose() * (ray.origin - s.p0);
  const Eigen::Vector3d d = s.rotation.transpose() * ray.direction;
  double t_near = -kNoHit, t_far = kNoHit;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-15) {
      if (std::abs(o[i]) > s.extent[i]) return kNoHit;
      continue;
    }
    double t1 = (-s.extent[i] - o[i]) / d[i];
    double t2 = (s.extent[i] - o[i]) / d[i];
    if (t1 > t2) std::swap(t1, t2);
    t_near = std::max(t_near, t1);
    t_far = std::min(t_far, t2);
    if (t_near > t_far) return kNoHit;
  }
  if (t_near > t_min && t_near < t_max) return t_near;
  if (t_far > t_min && t_far < t_max) return t_far;  // the ray starts inside
  return kNoHit;
}

// Roots of a t^2 + b t + c = 0 in ascending order (numerically stable form); false if none.
bool SolveQuadratic(double a, double b, double c, double& t1, double& t2) {
  const double disc = b * b - 4.0 * a * c;
  if (disc < 0.0 || a == 0.0) return false;
  const double sq = std::sqrt(disc);
  const double q = -0.5 * (b + (b >= 0.0 ? sq : -sq));
  if (q == 0.0) {
    t1 = t2 = 0.0;
    return true;
  }
  t1 = q / a;
  t2 = c / q;
  if (t1 > t2) std::swap(t1, t2);
  return true;
}

double IntersectCylinder(const Shape& s, const Ray& ray, double t_min, double t_max) {
  Eigen::Vector3d axis = s.p1 - s.p0;
  const double length = axis.norm();
  axis /= length;
  const double r = s.extent.x();
  const Eigen::Vector3d w = ray.origin - s.p0;
  const double dd = ray.direction.dot(axis);
  const double wa = w.dot(axis);
  const Eigen::Vector3d d_perp = ray.direction - dd * axis;
  const Eigen::Vector3d w_perp = w - wa * axis;
  double best = kNoHit;
  auto consider = [&](double t) {
    if (t > t_min && t < t_max && t < best) best = t;
  };
  double t1 = 0, t2 = 0;
  const double a = d_perp.squaredNorm();
  if (a > 1e-18 &&
      SolveQuadratic(a, 2.0 * w_perp.dot(d_perp), w_perp.squaredNorm() - r * r, t1, t2)) {
    for (double t : {t1, t2}) {
      const double h = wa + t * dd;
      if (h >= 0.0 && h <= length) consider(t);
    }
  }
  if (std::abs(dd) > 1e-18) {
    for (double h_cap : {0.0, length}) {
      const double t = (h_cap - wa) / dd;
      if ((w_perp + t * d_perp).squaredNorm() <= r * r) consider(t);
    }
  }
  return best;
}

double IntersectEllipsoid(const Shape& s, const Ray& ray, double t_min, double t_max) {
  const Eigen::Vector3d o =
      (s.rotation.transpose() * (ray.origin - s.p0)).cwiseQuotient(s.extent);
  const Eigen::Vector3d d = (s.rotation.transpose() * ray.direction).cwiseQuotient(s.extent);
  double t1 = 0, t2 = 0;
  if (!SolveQuadratic(d.squaredNorm(), 2.0 * o.dot(d), o.squaredNorm() - 1.0, t1, t2)) {
    return kNoHit;
  }
  if (t1 > t_min && t1 < t_max) return t1;
  if (t2 > t_min && t2 < t_max) return t2;
  return kNoHit;
}

Eigen::Vector3d ClosestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  // Voronoi-region walk (Ericson, Real-Time Collision Detection, 5.1.5).
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  }
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

double RobustLength(const double* v, int n) {
  double m = 0;
  for (int i = 0; i < n; ++i) m = std::max(m, std::abs(v[i]));
  if (m == 0) return 0;
  double sum = 0;
  for (int i = 0; i < n; ++i) sum += (v[i] / m) * (v[i] / m);
  return m * std::sqrt(sum);
}

// Root of F(s) = sum_i (r_i z_i / (s + r_i))^2 - 1 on the bracket Eberly derives; r[n-1] = 1.
double EllipsoidRoot(const double* r, const double* z, int n, double g) {
  double numer[3] = {};
  for (int i = 0; i < n; ++i) numer[i] = r[i] * z[i];
  double s0 = z[n - 1] - 1.0;
  double s1 = g < 0 ? 0.0 : RobustLength(numer, n) - 1.0;
  double s = 0;
  for (int iteration = 0; iteration < 2200; ++iteration) {  // bisection reaches 1 ulp
    s = 0.5 * (s0 + s1);
    if (s == s0 || s == s1) break;
    double sum = 0;
    for (int i = 0; i < n; ++i) {
      const double ratio = numer[i] / (s + r[i]);
      sum += ratio * ratio;
    }
    const double f = sum - 1.0;
    if (f > 0) {
      s0 = s;
    } else if (f < 0) {
      s1 = s;
    } else {
      break;
    }
  }
  return s;
}

// Distance from y (all components >= 0) to the ellipse/ellipsoid with e[0] >= e[1] >= ... > 0.
double DistanceSorted(const double* e, const double* y, double* x, int n) {
  if (n == 1) {
    x[0] = e[0];
    return std::abs(y[0] - e[0]);
  }
  // Components of y that are zero reduce the dimension (Eberly's case analysis).
  if (y[n - 1] > 0) {
    for (int i = 0; i < n - 1; ++i) {
      if (y[i] > 0) continue;
      // y[i] == 0: the closest point has x[i] = 0; solve in the remaining dimensions.
      double e2[3] = {}, y2[3] = {}, x2[3] = {};
      int m = 0;
      for (int j = 0; j < n; ++j) {
        if (j == i) continue;
        e2[m] = e[j];
        y2[m] = y[j];
        ++m;
      }
      const double dist = DistanceSorted(e2, y2, x2, m);
      m = 0;
      for (int j = 0; j < n; ++j) x[j] = j == i ? 0.0 : x2[m++];
      return dist;
    }
    double z[3] = {}, r[3] = {};
    double g = -1.0;
    for (int i = 0; i < n; ++i) {
      z[i] = y[i] / e[i];
      g += z[i] * z[i];
    }
    if (g == 0) {
      for (int i = 0; i < n; ++i) x[i] = y[i];
      return 0.0;
    }
    for (int i = 0; i < n; ++i) r[i] = (e[i] / e[n - 1]) * (e[i] / e[n - 1]);
    const double s = EllipsoidRoot(r, z, n, g);
    double sum = 0;
    for (int i = 0; i < n; ++i) {
      x[i] = r[i] * y[i] / (s + r[i]);
      sum += (x[i] - y[i]) * (x[i] - y[i]);
    }
    return std::sqrt(sum);
  }
  // y[n-1] == 0: the closest point may leave the plane (inside points near the flat axis).
  const double en = e[n - 1];
  double xde[3];
  bool inside_case = true;
  double discr = 1.0;
  for (int i = 0; i < n - 1; ++i) {
    const double denom = e[i] * e[i] - en * en;
    const double numer = e[i] * y[i];
    if (!(numer < denom)) {
      inside_case = false;
      break;
    }
    xde[i] = numer / denom;
    discr -= xde[i] * xde[i];
  }
  if (inside_case && discr > 0) {
    double sum = 0;
    for (int i = 0; i < n - 1; ++i) {
      x[i] = e[i] * xde[i];
      sum += (x[i] - y[i]) * (x[i] - y[i]);
    }
    x[n - 1] = en * std::sqrt(discr);
    sum += x[n - 1] * x[n - 1];
    return std::sqrt(sum);
  }
  const double dist = DistanceSorted(e, y, x, n - 1);
  x[n - 1] = 0.0;
  return dist;
}

}  // namespace

Shape MakeTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                   int surface) {
  Shape s;
  s.type = ShapeType::kTriangle;
  s.p0 = a;
  s.p1 = b;
  s.p2 = c;
  s.surface = surface;
  return s;
}

Shape MakeBox(const Eigen::Vector3d& center, const Eigen::Matrix3d& world_from_local,
              const Eigen::Vector3d& half_size, int surface) {
  Shape s;
  s.type = ShapeType::kBox;
  s.p0 = center;
  s.rotation = world_from_local;
  s.extent = half_size;
  s.surface = surface;
  return s;
}

Shape MakeCylinder(const Eigen::Vector3d& bottom, const Eigen::Vector3d& top, double radius,
                   int surface) {
  Shape s;
  s.type = ShapeType::kCylinder;
  s.p0 = bottom;
  s.p1 = top;
  s.extent = Eigen::Vector3d(radius, 0, 0);
  s.surface = surface;
  return s;
}

Shape MakeEllipsoid(const Eigen::Vector3d& center, const Eigen::Matrix3d& world_from_local,
                    const Eigen::Vector3d& semi_axes, int surface) {
  Shape s;
  s.type = ShapeType::kEllipsoid;
  s.p0 = center;
  s.rotation = world_from_local;
  s.extent = semi_axes;
  s.surface = surface;
  return s;
}

double IntersectShape(const Shape& shape, const Ray& ray, double t_min, double t_max) {
  switch (shape.type) {
    case ShapeType::kTriangle: return IntersectTriangle(shape, ray, t_min, t_max);
    case ShapeType::kBox: return IntersectBox(shape, ray, t_min, t_max);
    case ShapeType::kCylinder: return IntersectCylinder(shape, ray, t_min, t_max);
    case ShapeType::kEllipsoid: return IntersectEllipsoid(shape, ray, t_min, t_max);
  }
  return kNoHit;
}

SurfacePoint SurfaceAt(const Shape& s, const Eigen::Vector3d& point) {
  SurfacePoint out;
  switch (s.type) {
    case ShapeType::kTriangle: {
      const Eigen::Vector3d e1 = s.p1 - s.p0, e2 = s.p2 - s.p0;
      const Eigen::Vector3d n = e1.cross(e2);
      out.normal = n.normalized();
      // Barycentric coordinates of the point (it lies in the plane).
      const Eigen::Vector3d q = point - s.p0;
      const double d00 = e1.dot(e1), d01 = e1.dot(e2), d11 = e2.dot(e2);
      const double d20 = q.dot(e1), d21 = q.dot(e2);
      const double denom = d00 * d11 - d01 * d01;
      const double v = (d11 * d20 - d01 * d21) / denom;
      const double w = (d00 * d21 - d01 * d20) / denom;
      const Eigen::Vector2d uv = (1.0 - v - w) * s.uv0 + v * s.uv1 + w * s.uv2;
      out.local = Eigen::Vector3d(uv.x(), uv.y(), 0.0);
      break;
    }
    case ShapeType::kBox: {
      const Eigen::Vector3d q = s.rotation.transpose() * (point - s.p0);
      int face = 0;
      double best = -kNoHit;
      for (int i = 0; i < 3; ++i) {
        const double closeness = std::abs(q[i]) - s.extent[i];  // 0 on that face
        if (closeness > best) best = closeness, face = i;
      }
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[face] = q[face] >= 0 ? 1.0 : -1.0;
      out.normal = s.rotation * n;
      out.local = q;
      break;
    }
    case ShapeType::kCylinder: {
      Eigen::Vector3d axis = s.p1 - s.p0;
      const double length = axis.norm();
      axis /= length;
      const Eigen::Vector3d q = point - s.p0;
      const double h = q.dot(axis);
      const Eigen::Vector3d radial = q - h * axis;
      const double rho = radial.norm();
      const double side_gap = std::abs(rho - s.extent.x());
      const double cap_gap = std::min(std::abs(h), std::abs(length - h));
      if (side_gap <= cap_gap && rho > 0) {
        out.normal = radial / rho;
      } else {
        out.normal = h < 0.5 * length ? -axis : axis;
      }
      // A stable perpendicular basis for the angle coordinate.
      const Eigen::Vector3d helper =
          std::abs(axis.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
      const Eigen::Vector3d b1 = axis.cross(helper).normalized();
      const Eigen::Vector3d b2 = axis.cross(b1);
      out.local = Eigen::Vector3d(std::atan2(radial.dot(b2), radial.dot(b1)), h, rho);
      break;
    }
    case ShapeType::kEllipsoid: {
      const Eigen::Vector3d q = s.rotation.transpose() * (point - s.p0);
      const Eigen::Vector3d n = q.cwiseQuotient(s.extent.cwiseProduct(s.extent));
      out.normal = (s.rotation * n).normalized();
      out.local = q;
      break;
    }
  }
  return out;
}

double DistanceToEllipsoidSurface(const Eigen::Vector3d& semi_axes, const Eigen::Vector3d& point,
                                  Eigen::Vector3d* closest) {
  // Sort the axes in decreasing order and reflect the point into the first octant.
  std::array<int, 3> order = {0, 1, 2};
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return semi_axes[a] > semi_axes[b]; });
  double e[3], y[3], x[3];
  for (int i = 0; i < 3; ++i) {
    e[i] = semi_axes[order[i]];
    y[i] = std::abs(point[order[i]]);
  }
  const double dist = DistanceSorted(e, y, x, 3);
  if (closest) {
    for (int i = 0; i < 3; ++i) {
      (*closest)[order[i]] = std::copysign(x[i], point[order[i]]);
    }
  }
  return dist;
}

double SignedDistance(const Shape& s, const Eigen::Vector3d& point) {
  switch (s.type) {
    case ShapeType::kTriangle:
      return (point - ClosestPointOnTriangle(point, s.p0, s.p1, s.p2)).norm();
    case ShapeType::kBox: {
      const Eigen::Vector3d q =
          (s.rotation.transpose() * (point - s.p0)).cwiseAbs() - s.extent;
      const double outside = q.cwiseMax(0.0).norm();
      const double inside = std::min(q.maxCoeff(), 0.0);
      return outside + inside;
    }
    case ShapeType::kCylinder: {
      Eigen::Vector3d axis = s.p1 - s.p0;
      const double length = axis.norm();
      axis /= length;
      const Eigen::Vector3d q = point - 0.5 * (s.p0 + s.p1);
      const double h = q.dot(axis);
      const double rho = (q - h * axis).norm();
      const Eigen::Vector2d d(rho - s.extent.x(), std::abs(h) - 0.5 * length);
      return std::min(std::max(d.x(), d.y()), 0.0) + d.cwiseMax(0.0).norm();
    }
    case ShapeType::kEllipsoid: {
      const Eigen::Vector3d q = s.rotation.transpose() * (point - s.p0);
      const double dist = DistanceToEllipsoidSurface(s.extent, q);
      const bool inside = q.cwiseQuotient(s.extent).squaredNorm() < 1.0;
      return inside ? -dist : dist;
    }
  }
  return kNoHit;
}

void ShapeBounds(const Shape& s, Eigen::Vector3d& lo, Eigen::Vector3d& hi) {
  switch (s.type) {
    case ShapeType::kTriangle:
      lo = s.p0.cwiseMin(s.p1).cwiseMin(s.p2);
      hi = s.p0.cwiseMax(s.p1).cwiseMax(s.p2);
      return;
    case ShapeType::kBox: {
      const Eigen::Vector3d half = s.rotation.cwiseAbs() * s.extent;
      lo = s.p0 - half;
      hi = s.p0 + half;
      return;
    }
    case ShapeType::kCylinder: {
      const Eigen::Vector3d axis = (s.p1 - s.p0).normalized();
      Eigen::Vector3d half;
      for (int i = 0; i < 3; ++i) {
        half[i] = s.extent.x() * std::sqrt(std::max(0.0, 1.0 - axis[i] * axis[i]));
      }
      lo = s.p0.cwiseMin(s.p1) - half;
      hi = s.p0.cwiseMax(s.p1) + half;
      return;
    }
    case ShapeType::kEllipsoid: {
      Eigen::Vector3d half;
      for (int i = 0; i < 3; ++i) {
        half[i] = s.rotation.row(i).transpose().cwiseProduct(s.extent).norm();
      }
      lo = s.p0 - half;
      hi = s.p0 + half;
      return;
    }
  }
}

}  // namespace landmarker::sim

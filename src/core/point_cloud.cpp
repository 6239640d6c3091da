#include "landmarker/core/point_cloud.h"

#include <stdexcept>

namespace landmarker {
namespace {

template <class T>
void ReserveIfUsed(std::vector<T>& channel, std::size_t n) {
  if (!channel.empty()) channel.reserve(n);
}

template <class T>
void PushIfUsed(std::vector<T>& to, const std::vector<T>& from, std::size_t i) {
  if (!from.empty()) to.push_back(from[i]);
}

template <class T>
void SelectInto(std::vector<T>& to, const std::vector<T>& from, const std::vector<std::size_t>& idx) {
  if (from.empty()) return;
  to.reserve(idx.size());
  for (std::size_t i : idx) to.push_back(from[i]);
}

template <class T>
void CheckChannel(const std::vector<T>& channel, std::size_t n, const char* name) {
  if (!channel.empty() && channel.size() != n) {
    throw std::logic_error(std::string("PointCloud channel '") + name + "' has the wrong size");
  }
}

}  // namespace

void PointCloud::Reserve(std::size_t n) {
  points.reserve(n);
  ReserveIfUsed(intensity, n);
  ReserveIfUsed(time, n);
  ReserveIfUsed(ring, n);
  ReserveIfUsed(label, n);
  ReserveIfUsed(rgb, n);
  ReserveIfUsed(source, n);
  for (auto& e : extra) ReserveIfUsed(e.values, n);
}

void PointCloud::PushFrom(const PointCloud& other, std::size_t i) {
  points.push_back(other.points[i]);
  PushIfUsed(intensity, other.intensity, i);
  PushIfUsed(time, other.time, i);
  PushIfUsed(ring, other.ring, i);
  PushIfUsed(label, other.label, i);
  PushIfUsed(rgb, other.rgb, i);
  PushIfUsed(source, other.source, i);
  if (extra.size() < other.extra.size()) {
    for (std::size_t e = extra.size(); e < other.extra.size(); ++e) extra.push_back({other.extra[e].name, {}});
  }
  for (std::size_t e = 0; e < other.extra.size(); ++e) extra[e].values.push_back(other.extra[e].values[i]);
}

PointCloud PointCloud::Select(const std::vector<std::size_t>& indices) const {
  PointCloud out;
  out.origin = origin;
  SelectInto(out.points, points, indices);
  SelectInto(out.intensity, intensity, indices);
  SelectInto(out.time, time, indices);
  SelectInto(out.ring, ring, indices);
  SelectInto(out.label, label, indices);
  SelectInto(out.rgb, rgb, indices);
  SelectInto(out.source, source, indices);
  for (const auto& e : extra) {
    ExtraChannel channel{e.name, {}};
    SelectInto(channel.values, e.values, indices);
    out.extra.push_back(std::move(channel));
  }
  return out;
}

void PointCloud::CheckConsistent() const {
  const std::size_t n = points.size();
  CheckChannel(intensity, n, "intensity");
  CheckChannel(time, n, "time");
  CheckChannel(ring, n, "ring");
  CheckChannel(label, n, "label");
  CheckChannel(rgb, n, "rgb");
  CheckChannel(source, n, "source");
  for (const auto& e : extra) CheckChannel(e.values, n, e.name.c_str());
}

}  // namespace landmarker

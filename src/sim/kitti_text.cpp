#include "kitti_text.h"

#include "landmarker/core/error.h"

#include <fmt/format.h>

#include <cstdio>
#include <ctime>

namespace landmarker::sim {
namespace {

std::tm UtcOf(std::int64_t ns) {
  std::int64_t seconds = ns / 1000000000;
  if (ns % 1000000000 < 0) --seconds;
  const std::time_t t = static_cast<std::time_t>(seconds);
  std::tm tm{};
  gmtime_r(&t, &tm);
  return tm;
}

std::int64_t Fraction(std::int64_t ns) {
  const std::int64_t f = ns % 1000000000;
  return f < 0 ? f + 1000000000 : f;
}

}  // namespace

std::int64_t ParseUtcTime(const std::string& text, const std::string& key) {
  int year = 0, month = 0, day = 0, hour = 0, minute = 0, second = 0, used = 0;
  if (std::sscanf(text.c_str(), "%4d-%2d-%2d %2d:%2d:%2d%n", &year, &month, &day, &hour, &minute,
                  &second, &used) != 6 ||
      month < 1 || month > 12 || day < 1 || day > 31 || hour > 23 || minute > 59 || second > 60 ||
      year < 1970 || year > 2200) {
    throw ConfigError(fmt::format("{}: must be a UTC time YYYY-MM-DD HH:MM:SS, got '{}'", key, text));
  }
  std::int64_t fraction = 0;
  std::size_t pos = static_cast<std::size_t>(used);
  if (pos < text.size()) {
    if (text[pos] != '.') throw ConfigError(fmt::format("{}: unexpected '{}' in '{}'", key, text.substr(pos), text));
    int digits = 0;
    for (++pos; pos < text.size(); ++pos, ++digits) {
      if (text[pos] < '0' || text[pos] > '9' || digits >= 9) {
        throw ConfigError(fmt::format("{}: bad fraction of a second in '{}'", key, text));
      }
      fraction = fraction * 10 + (text[pos] - '0');
    }
    for (; digits < 9; ++digits) fraction *= 10;
  }
  std::tm tm{};
  tm.tm_year = year - 1900;
  tm.tm_mon = month - 1;
  tm.tm_mday = day;
  tm.tm_hour = hour;
  tm.tm_min = minute;
  tm.tm_sec = second;
  const std::time_t t = timegm(&tm);
  return static_cast<std::int64_t>(t) * 1000000000 + fraction;
}

std::string FormatKittiTimestamp(std::int64_t ns) {
  const std::tm tm = UtcOf(ns);
  return fmt::format("{:04d}-{:02d}-{:02d} {:02d}:{:02d}:{:02d}.{:09d}", tm.tm_year + 1900, tm.tm_mon + 1,
                     tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, Fraction(ns));
}

std::string FormatDateFolder(std::int64_t ns) {
  const std::tm tm = UtcOf(ns);
  return fmt::format("{:04d}_{:02d}_{:02d}", tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday);
}

std::string FormatCalibTime(std::int64_t ns) {
  static const char* const kMonths[] = {"Jan", "Feb", "Mar", "Apr", "May", "Jun",
                                        "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"};
  const std::tm tm = UtcOf(ns);
  return fmt::format("{:02d}-{}-{:04d} {:02d}:{:02d}:{:02d}", tm.tm_mday, kMonths[tm.tm_mon],
                     tm.tm_year + 1900, tm.tm_hour, tm.tm_min, tm.tm_sec);
}

std::string FormatOxtsLine(const OxtsRecord& r) {
  return fmt::format(
      "{} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {}\n",
      r.position.latitude, r.position.longitude, r.position.altitude, r.roll, r.pitch, r.yaw, r.vn,
      r.ve, r.vf, r.vl, r.vu, r.accel_body.x(), r.accel_body.y(), r.accel_body.z(),
      r.accel_level.x(), r.accel_level.y(), r.accel_level.z(), r.rate_body.x(), r.rate_body.y(),
      r.rate_body.z(), r.rate_level.x(), r.rate_level.y(), r.rate_level.z(), r.pos_accuracy,
      r.vel_accuracy, r.navstat, r.numsats, r.posmode, r.velmode, r.orimode);
}

const std::string& OxtsDataFormat() {
  static const std::string text =
      "lat:   latitude of the oxts-unit (deg)\n"
      "lon:   longitude of the oxts-unit (deg)\n"
      "alt:   altitude of the oxts-unit (m)\n"
      "roll:  roll angle (rad),    0 = level, positive = left side up,      range: -pi   .. +pi\n"
      "pitch: pitch angle (rad),   0 = level, positive = front down,        range: -pi/2 .. +pi/2\n"
      "yaw:   heading (rad),       0 = east,  positive = counter clockwise, range: -pi   .. +pi\n"
      "vn:    velocity towards north (m/s)\n"
      "ve:    velocity towards east (m/s)\n"
      "vf:    forward velocity, i.e. parallel to earth-surface (m/s)\n"
      "vl:    leftward velocity, i.e. parallel to earth-surface (m/s)\n"
      "vu:    upward velocity, i.e. perpendicular to earth-surface (m/s)\n"
      "ax:    acceleration in x, i.e. in direction of vehicle front (m/s^2)\n"
      "ay:    acceleration in y, i.e. in direction of vehicle left (m/s^2)\n"
      "ay:    acceleration in z, i.e. in direction of vehicle top (m/s^2)\n"
      "af:    forward acceleration (m/s^2)\n"
      "al:    leftward acceleration (m/s^2)\n"
      "au:    upward acceleration (m/s^2)\n"
      "wx:    angular rate around x (rad/s)\n"
      "wy:    angular rate around y (rad/s)\n"
      "wz:    angular rate around z (rad/s)\n"
      "wf:    angular rate around forward axis (rad/s)\n"
      "wl:    angular rate around leftward axis (rad/s)\n"
      "wu:    angular rate around upward axis (rad/s)\n"
      "pos_accuracy:  velocity accuracy (north/east in m)\n"
      "vel_accuracy:  velocity accuracy (north/east in m/s)\n"
      "navstat:       navigation status (see navstat_to_string)\n"
      "numsats:       number of satellites tracked by primary GPS receiver\n"
      "posmode:       position mode of primary GPS receiver (see gps_mode_to_string)\n"
      "velmode:       velocity mode of primary GPS receiver (see gps_mode_to_string)\n"
      "orimode:       orientation mode of primary GPS receiver (see gps_mode_to_string)\n";
  return text;
}

}  // namespace landmarker::sim

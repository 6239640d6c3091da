#include "landmarker/core/version.h"

#include <Eigen/Core>
#include <GeographicLib/Constants.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/core/version.hpp>
#include <pcl/pcl_config.h>
#include <yaml-cpp/yaml.h>

#include <fmt/format.h>

namespace landmarker {

std::string VersionString() { return LANDMARKER_VERSION; }

std::string DependencyVersions() {
  return fmt::format(
      "PCL {}\nOpenCV {}\nEigen {}.{}.{}\nGeographicLib {}\nnlohmann-json {}.{}.{}\nfmt {}.{}.{}\n",
      PCL_VERSION_PRETTY, CV_VERSION, EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION,
      GEOGRAPHICLIB_VERSION_STRING, NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR,
      NLOHMANN_JSON_VERSION_PATCH, FMT_VERSION / 10000, FMT_VERSION / 100 % 100,
      FMT_VERSION % 100);
}

}  // namespace landmarker

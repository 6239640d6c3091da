#pragma once
// The library version (from CMake's project version) and the build's dependency versions.

#include <string>

namespace landmarker {

/// "0.1.0".
std::string VersionString();
/// One line per dependency: "PCL 1.13.0", "OpenCV 4.6.0", ...
std::string DependencyVersions();

}  // namespace landmarker

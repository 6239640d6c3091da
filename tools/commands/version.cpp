// landmarker version: the tool's version and the versions of the libraries it was built with.
#include "cli.h"

#include "landmarker/core/version.h"

#include <cstdio>

namespace landmarker::cli {
namespace {

int RunVersion(Invocation&) {
  std::printf("landmarker %s\n%s", VersionString().c_str(), DependencyVersions().c_str());
  return 0;
}

const bool kRegistered = Register({
    .name = "version",
    .summary = "print the version and the library versions",
    .run = RunVersion,
});

}  // namespace
}  // namespace landmarker::cli

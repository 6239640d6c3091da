#pragma once
// Applies a YAML tree onto options structs through their Visit() lists, with errors that name
// the source, the dotted key and what is allowed.

#include "landmarker/config/fields.h"

#include <yaml-cpp/yaml.h>

#include <functional>
#include <string>

namespace landmarker {

void ApplyYamlTree(const YAML::Node& root, const std::string& source,
                   const std::function<void(FieldVisitor&)>& visit);

}  // namespace landmarker

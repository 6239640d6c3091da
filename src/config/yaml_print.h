#pragma once
// Prints options structs as YAML (optionally with each field's doc as a comment above it).

#include "landmarker/config/fields.h"

#include <functional>
#include <string>

namespace landmarker {

std::string PrintYaml(const std::function<void(FieldVisitor&)>& visit, bool comments,
                      const std::string& header);

}  // namespace landmarker

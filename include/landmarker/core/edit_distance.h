#pragma once
// Levenshtein distance, for the "did you mean" hints of the config keys and the CLI's options.

#include <cstddef>
#include <string>

namespace landmarker {

/// Fewest single-character insertions, deletions and substitutions that turn a into b.
std::size_t EditDistance(const std::string& a, const std::string& b);

}  // namespace landmarker

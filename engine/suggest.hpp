// "Did you mean" for misspelt names: the closest candidate by edit distance.
#pragma once

#include <string>
#include <vector>

namespace ewhflex {

// Returns " (did you mean 'x'?)" for the closest candidate within a small edit distance, or
// an empty string when nothing is close.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace ewhflex

// "Did you mean" for misspelt names: the closest candidate by edit distance.
#pragma once

#include <string>
#include <vector>

namespace ewhflex {

// Returns " (did you mean 'x'?)" for the closest candidate within a small edit distance, or
// an empty string when nothing is close.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

// At most `count` candidates, the closest to `word` first (ties in the candidates' order): a
// hint of bounded size however long the list is (an areas table may have 10^6 rows).
std::vector<std::string> closest_names(const std::string& word,
                                       const std::vector<std::string>& candidates,
                                       std::size_t count);

}  // namespace ewhflex

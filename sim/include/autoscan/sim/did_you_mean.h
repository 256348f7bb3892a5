#pragma once
/// Suggestions for misspelt names in error messages.

#include <string>
#include <vector>

namespace autoscan::sim {

/// Closest candidate by edit distance, or empty when nothing is close.
std::string DidYouMean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace autoscan::sim

#pragma once
/// Suggestions for misspelt names in error messages.

#include <string>
#include <vector>

namespace autoscan::core {

/// Closest candidate by edit distance, or empty when nothing is close (more than a third of the
/// word's letters, and at least two, would have to change).
std::string DidYouMean(const std::string& word, const std::vector<std::string>& candidates);

/// " (did you mean 'x'?)" for the closest candidate, or "" when nothing is close.
std::string DidYouMeanSuffix(const std::string& word, const std::vector<std::string>& candidates);

/// The candidates joined by ", ".
std::string JoinNames(const std::vector<std::string>& names);

}  // namespace autoscan::core

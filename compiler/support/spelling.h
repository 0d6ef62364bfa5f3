#pragma once
/// @file
/// "Did you mean ...?" suggestions for misspelt names.

#include <optional>
#include <string>
#include <vector>

namespace bondc {

/// The candidate closest to `word` by edit distance, if one is close enough
/// to be a plausible typo (distance at most a third of the word's length;
/// words shorter than three letters get no suggestion).
std::optional<std::string> closest_spelling(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace bondc

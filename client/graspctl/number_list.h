#pragma once
// The comma lists of graspctl's flags and batch manifests ("0.1,0.05,0.03").

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace graspd::graspctl {

// "a,b,c" → numbers; std::nullopt (with *why set) unless every item is a
// finite number and the count is in [min_count, max_count].
std::optional<std::vector<double>> ParseNumberList(const std::string& text, std::size_t min_count,
                                                   std::size_t max_count, std::string* why);

}  // namespace graspd::graspctl

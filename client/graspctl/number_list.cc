#include "client/graspctl/number_list.h"

#include <charconv>
#include <cmath>
#include <sstream>

namespace graspd::graspctl {

std::optional<std::vector<double>> ParseNumberList(const std::string& text, std::size_t min_count,
                                                   std::size_t max_count, std::string* why) {
  std::vector<double> out;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    double v = 0;
    const char* end = item.data() + item.size();
    auto [ptr, ec] = std::from_chars(item.data(), end, v);
    if (item.empty() || ec != std::errc() || ptr != end || !std::isfinite(v)) {
      *why = "'" + item + "' is not a finite number";
      return std::nullopt;
    }
    out.push_back(v);
  }
  if (!text.empty() && text.back() == ',') {
    *why = "trailing comma";
    return std::nullopt;
  }
  if (out.size() < min_count || out.size() > max_count) {
    *why =
        "expected " +
        (min_count == max_count ? std::to_string(min_count)
                                : std::to_string(min_count) + " to " + std::to_string(max_count)) +
        " comma-separated numbers, got " + std::to_string(out.size());
    return std::nullopt;
  }
  return out;
}

}  // namespace graspd::graspctl

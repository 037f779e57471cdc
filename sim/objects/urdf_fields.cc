#include "sim/objects/urdf_fields.h"

#include <cmath>
#include <cstdlib>

namespace graspd::sim {
namespace {

// Built with append: GCC 12 reports a false -Wrestrict for "literal" + std::string.
std::string Concat(std::string_view a, std::string_view b, std::string_view c = {}) {
  std::string out;
  out.reserve(a.size() + b.size() + c.size());
  out.append(a).append(b).append(c);
  return out;
}

// The value of attribute `name` inside the first tag `<tag ...>` at or after `from`, within `end`.
std::optional<std::string> AttributeOf(std::string_view text, std::string_view tag,
                                       std::string_view name, std::size_t from = 0,
                                       std::size_t end = std::string_view::npos) {
  const std::string open = Concat("<", tag);
  for (std::size_t at = text.find(open, from); at != std::string_view::npos && at < end;
       at = text.find(open, at + 1)) {
    const char after = at + open.size() < text.size() ? text[at + open.size()] : '\0';
    if (after != ' ' && after != '\t' && after != '\n' && after != '/' && after != '>') continue;
    const std::size_t close = text.find('>', at);
    if (close == std::string_view::npos) return std::nullopt;
    const std::string_view element = text.substr(at, close - at);
    const std::string key = Concat(" ", name, "=\"");
    std::size_t k = element.find(key);
    if (k == std::string_view::npos) {
      const std::string key_nl = Concat("\n", name, "=\"");
      k = element.find(key_nl);
      if (k == std::string_view::npos) return std::nullopt;
    }
    const std::size_t begin = k + key.size();
    const std::size_t stop = element.find('"', begin);
    if (stop == std::string_view::npos) return std::nullopt;
    return std::string(element.substr(begin, stop - begin));
  }
  return std::nullopt;
}

std::optional<double> ParseNumber(const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0' || !std::isfinite(v)) return std::nullopt;
  return v;
}

// The mesh filename inside the section <section> ... </section>.
std::string MeshIn(std::string_view text, std::string_view section) {
  const std::size_t begin = text.find(Concat("<", section));
  if (begin == std::string_view::npos) return "";
  const std::size_t end = text.find(Concat("</", section), begin);
  return AttributeOf(text, "mesh", "filename", begin, end).value_or("");
}

}  // namespace

Result<UrdfFields> ParseUrdfFields(std::string_view text, const std::string& file) {
  UrdfFields fields;
  const auto mass = AttributeOf(text, "mass", "value");
  if (!mass) return InvalidArgument(file + ".mass", "no <mass value=\"...\"/> element");
  const auto mass_kg = ParseNumber(*mass);
  if (!mass_kg || *mass_kg <= 0) {
    return InvalidArgument(file + ".mass",
                           "must be a positive number of kg (got \"" + *mass + "\")");
  }
  fields.mass_kg = *mass_kg;
  if (const auto mu = AttributeOf(text, "lateral_friction", "value")) {
    const auto value = ParseNumber(*mu);
    if (!value || *value < 0) {
      return InvalidArgument(file + ".lateral_friction",
                             "must be a number >= 0 (got \"" + *mu + "\")");
    }
    fields.lateral_friction = *value;
  }
  fields.visual_mesh = MeshIn(text, "visual");
  fields.collision_mesh = MeshIn(text, "collision");
  if (fields.collision_mesh.empty()) {
    return InvalidArgument(file + ".collision", "no <collision><geometry><mesh filename=...>");
  }
  return fields;
}

}  // namespace graspd::sim

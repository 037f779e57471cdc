#include <cstdint>
#include <limits>

#include "core/io/text_scan.h"
#include "core/mesh/mesh_readers.h"

namespace graspd::mesh_internal {

MaybeError AppendTextVertex(std::string_view rest, std::string_view line, const char* form,
                            const std::string& field, const std::string& where,
                            TriangleMesh& mesh) {
  Eigen::Vector3f p;
  for (int axis = 0; axis < 3; ++axis) {
    std::string_view token;
    if (!io_internal::NextToken(rest, token) || !io_internal::ParseNumber(token, p[axis])) {
      return InvalidArgument(field,
                             where + "expected '" + form + "', found " + io_internal::Quoted(line));
    }
  }
  if (!p.allFinite()) return InvalidArgument(field, where + "non-finite vertex");
  if (mesh.vertices.size() >= std::numeric_limits<std::uint32_t>::max()) {
    return InvalidArgument(field, where + "too many vertices");
  }
  mesh.vertices.push_back(p);
  return std::nullopt;
}

}  // namespace graspd::mesh_internal

#include "client/graspctl/response_json.h"

#include <google/protobuf/util/json_util.h>

#include <cstdio>
#include <sstream>

namespace graspd::graspctl {

std::string ResponseToJson(const graspd::v1::PlanGraspsResponse& response) {
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  options.always_print_primitive_fields = true;
  options.add_whitespace = true;
  std::string json;
  // Printing a well-formed message cannot fail; report it rather than assume.
  auto status = google::protobuf::util::MessageToJsonString(response, &json, options);
  if (!status.ok()) return "{\"error\": \"JSON conversion failed\"}";
  return json;
}

std::string ResponseSummary(const graspd::v1::PlanGraspsResponse& r) {
  std::ostringstream out;
  char line[256];
  out << r.objects_size() << " object(s), " << r.grasps_size() << " grasp(s), " << r.input_points()
      << " input points, " << r.total_ms() << " ms";
  if (!r.request_id().empty()) out << " [request " << r.request_id() << "]";
  out << "\n";
  if (r.has_support_plane()) {
    const auto& p = r.support_plane();
    std::snprintf(line, sizeof line, "plane: n = (%.3f, %.3f, %.3f), d = %.3f m, %u inliers\n",
                  p.normal().x(), p.normal().y(), p.normal().z(), p.d_m(), p.inlier_count());
    out << line;
  }
  for (const auto& o : r.objects()) {
    const auto& c = o.centroid();
    const auto& s = o.collision_box().size_m();
    std::snprintf(line, sizeof line,
                  "object %u %s: centroid (%.3f, %.3f, %.3f) m, box %.3f x %.3f x %.3f m, %u pts",
                  o.id(), o.label().c_str(), c.x(), c.y(), c.z(), s.x(), s.y(), s.z(),
                  o.point_count());
    out << line;
    if (!o.no_grasp_reason().empty()) out << " (no grasp: " << o.no_grasp_reason() << ")";
    out << "\n";
  }
  for (const auto& g : r.grasps()) {
    const auto& p = g.pose().position();
    std::snprintf(line, sizeof line,
                  "grasp on object %u: %s at (%.3f, %.3f, %.3f) m, opening %.3f m, score %.2f\n",
                  g.object_id(), graspd::v1::ApproachKind_Name(g.approach()).c_str(), p.x(), p.y(),
                  p.z(), g.opening_m(), g.score());
    out << line;
  }
  if (r.grasps_size() == 0 && !r.reason().empty()) out << "no grasps: " << r.reason() << "\n";
  for (const auto& t : r.stage_timings()) out << "  " << t.stage() << ": " << t.ms() << " ms\n";
  return out.str();
}

}  // namespace graspd::graspctl

#pragma once
// What `graspctl demo` writes for a DemonstrationResult, into one folder:
//  <part>_grasp.ply, <part>_contact.ply: the model points (part frame, m),
//    red channel = the equalized count (0-255), green = blue = 0, as in the
//    assembly paper's maps;
//  <part>_maps.png: the grasp (left) and contact (right) maps drawn as an
//    orthographic view along the part's thinnest bounding-box axis, touched
//    points in red by equalized count over grey;
//  trajectories.json: per part the timed poses X_CP, per finger the timed p_CF.
// And a JSON (or text) summary for stdout. Errors: INVALID_ARGUMENT naming the
// path that could not be written.

#include <string>

#include "core/common/result.h"
#include "graspd/v1/demonstration_service.pb.h"

namespace graspd::graspctl {

// Writes every file; the summary (JSON object) lists them.
Result<std::string> WriteDemoOutputs(const v1::DemonstrationResult& result,
                                     const std::string& out_dir);

std::string DemoSummaryText(const std::string& summary_json);

}  // namespace graspd::graspctl

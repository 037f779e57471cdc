#pragma once
// Input checks of DemonstrationAnalyzer, kept apart from the accumulation so a
// rejected frame provably changes nothing. Internal to core/demonstration.

#include <optional>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/pipelines/demonstration/demonstration_analyzer.h"

namespace graspd::demonstration_internal {

MaybeError ValidateSetup(const std::vector<DemonstrationPart>& parts,
                         const std::vector<std::string>& finger_names,
                         const DemonstrationConfig& config);

MaybeError ValidateFrame(double t_s, std::optional<double> previous_t_s, std::size_t num_parts,
                         std::size_t num_fingers, const std::vector<std::optional<Pose>>& X_CP,
                         const std::optional<std::vector<Eigen::Vector3d>>& p_CF);

}  // namespace graspd::demonstration_internal

#pragma once
// What `graspctl demo` streams to DemonstrationService.AnalyzeDemonstration:
// the inputs its arguments name, loaded (the set-up with --object-mesh
// applied and the glove's fingers in the set-up's order, the glove samples,
// and the marker frames or the object pose tracks), and the stream's messages
// built from them. Errors: INVALID_ARGUMENT naming the file or JSON key.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "client/graspctl/commands/demo_command.h"
#include "client/graspctl/demo_frames.h"
#include "client/graspctl/demo_inputs.h"
#include "core/common/result.h"
#include "graspd/v1/demonstration_service.pb.h"

namespace graspd::graspctl {

struct DemoStreamInputs {
  v1::DemonstrationSetup setup;
  std::optional<GloveSamples> glove;
  std::optional<FrameSource> frames;  // marker source
  std::vector<ObjectMotion> motions;  // mocap source
};

// Expects arguments that passed the demo command's checks (every NAME=FILE well formed).
Result<DemoStreamInputs> LoadDemoStreamInputs(const DemoArgs& demo);

// "NAME=VALUE" → {NAME, VALUE}; false when either side is empty.
bool SplitAssignment(const std::string& text, std::string* name, std::string* value);

// Sample i of the glove; frame k of every object track (tracks shorter than k
// are left out); one marker frame.
v1::AnalyzeDemonstrationRequest GloveRequest(const GloveSamples& glove, std::size_t i);
v1::AnalyzeDemonstrationRequest PosesRequest(const std::vector<ObjectMotion>& motions,
                                             std::size_t k);
v1::AnalyzeDemonstrationRequest FrameRequest(EncodedFrame frame);

}  // namespace graspd::graspctl

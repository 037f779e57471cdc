#include "client/graspctl/commands/demo_command.h"

#include <CLI/CLI.hpp>

#include <limits>
#include <thread>

#include "client/channel_credentials.h"
#include "client/graspctl/commands.h"
#include "client/graspctl/demo_outputs.h"
#include "client/graspctl/demo_requests.h"
#include "client/graspd_client.h"
#include "graspd/v1/demonstration_service.grpc.pb.h"

namespace graspd::graspctl {
namespace {

std::string CheckDemoArgs(const DemoArgs& args) {
  const bool frames = !args.frames_dir.empty();
  const bool motion = !args.object_motions.empty();
  if (frames == motion) return UsageError("exactly one of --frames, --object-motion is required");
  if (!args.glove_csv.empty() && !args.glove_bvh.empty()) {
    return UsageError("at most one of --glove-csv, --glove-bvh");
  }
  std::string name, value;
  for (const std::string& m : args.object_meshes) {
    if (!SplitAssignment(m, &name, &value)) {
      return UsageError("--object-mesh: expected NAME=FILE");
    }
  }
  for (const std::string& m : args.object_motions) {
    if (!SplitAssignment(m, &name, &value)) {
      return UsageError("--object-motion: expected NAME=FILE");
    }
  }
  return "";
}

}  // namespace

AddedCommand AddDemoCommand(CLI::App& app, GraspctlArgs& args) {
  DemoArgs& demo = args.demo;
  CLI::App* cmd = app.add_subcommand("demo", "grasp and contact maps from a demonstration");
  cmd->add_option("--setup", demo.setup_path, "set-up JSON (see demo_setup.h)")->required();
  cmd->add_option("--frames", demo.frames_dir, "folder of PNG/JPEG marker frames, or a video");
  cmd->add_option("--fps", demo.fps,
                  "frame rate for a folder without timestamps.txt (default 30) or a video "
                  "(default: its own)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--glove-csv", demo.glove_csv, "glove samples: t,<finger>_x,_y,_z,...");
  cmd->add_option("--glove-bvh", demo.glove_bvh, "glove samples from a hand skeleton BVH");
  cmd->add_option("--object-mesh", demo.object_meshes, "NAME=FILE: mesh of part NAME");
  cmd->add_option("--object-motion", demo.object_motions, "NAME=FILE.bvh: pose track of NAME");
  cmd->add_option("--mocap-metres-per-unit", demo.mocap_metres_per_unit,
                  "BVH length unit in metres (e.g. 0.1 for decimetres)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--stride", demo.stride, "send every Nth BVH frame")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  cmd->add_option("--out", demo.out_dir, "output folder (PLY, PNG, trajectories.json)")->required();
  cmd->add_flag("--json", demo.json, "print the result summary as JSON");
  cmd->add_option("--deadline-ms", demo.deadline_ms)->capture_default_str();
  return {cmd, [&demo] { return CheckDemoArgs(demo); }};
}

int RunDemo(const GraspctlArgs& args, std::ostream& out, std::ostream& err) {
  Result<DemoStreamInputs> inputs = LoadDemoStreamInputs(args.demo);
  if (!inputs.ok()) return ReportLocalError(inputs.error(), err);
  DemoStreamInputs& in = *inputs;

  const client::ClientOptions options = ClientOptionsFor(args);
  auto stub = v1::DemonstrationService::NewStub(client::CreateClientChannel(options));
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() +
                       std::chrono::milliseconds(args.demo.deadline_ms));
  client::AddBearerToken(context, options.token);
  auto stream = stub->AnalyzeDemonstration(&context);

  std::optional<Error> local_error;
  std::thread writer([&] {
    v1::AnalyzeDemonstrationRequest setup;
    *setup.mutable_setup() = in.setup;
    bool open = stream->Write(setup);
    std::size_t g = 0;
    const std::size_t glove_count = in.glove ? in.glove->t_s.size() : 0;
    // Glove samples up to a frame's time go first, so the server can process it at once.
    auto send_glove_until = [&](double t) {
      for (; open && g < glove_count && in.glove->t_s[g] <= t; ++g) {
        open = stream->Write(GloveRequest(*in.glove, g));
      }
    };
    if (in.frames) {
      while (open) {
        Result<std::optional<EncodedFrame>> frame = in.frames->Next();
        if (!frame.ok()) {
          local_error = frame.error();
          context.TryCancel();
          break;
        }
        if (!frame->has_value()) break;
        send_glove_until((*frame)->t_s);
        if (open) open = stream->Write(FrameRequest(std::move(**frame)));
      }
    } else {
      for (std::size_t k = 0; open && k < in.motions[0].t_s.size(); ++k) {
        send_glove_until(in.motions[0].t_s[k]);
        if (open) open = stream->Write(PosesRequest(in.motions, k));
      }
    }
    send_glove_until(std::numeric_limits<double>::infinity());
    if (open && !local_error) {
      v1::AnalyzeDemonstrationRequest finish;
      finish.mutable_finish();
      stream->Write(finish);
    }
    stream->WritesDone();
  });
  std::optional<v1::DemonstrationResult> result;
  v1::AnalyzeDemonstrationResponse response;
  while (stream->Read(&response)) {
    if (response.has_result()) result = response.result();
  }
  writer.join();
  const grpc::Status status = stream->Finish();
  if (local_error) return ReportLocalError(*local_error, err);
  if (!status.ok()) return ReportRpcError(status, err);
  if (!result) {
    err << "error: INTERNAL: the stream ended without a result\n";
    return kExitRpcError;
  }
  Result<std::string> summary = WriteDemoOutputs(*result, args.demo.out_dir);
  if (!summary.ok()) return ReportLocalError(summary.error(), err);
  out << (args.demo.json ? *summary + "\n" : DemoSummaryText(*summary));
  return kExitOk;
}

}  // namespace graspd::graspctl

#include "client/graspctl/commands/capture_command.h"

#include <unistd.h>
#include <CLI/CLI.hpp>

#include "client/graspctl/capture_inputs.h"
#include "client/graspctl/capture_output.h"
#include "client/graspctl/commands.h"
#include "client/graspctl/progress_bar.h"
#include "client/graspd_client.h"

namespace graspd::graspctl {

AddedCommand AddCaptureCommand(CLI::App& app, GraspctlArgs& args) {
  CaptureArgs& capture = args.capture;
  CLI::App* cmd = app.add_subcommand(
      "capture", "reconstruct a phone capture (images with poses, or a PLY) and plan grasps");
  cmd->add_option("path", capture.path,
                  "transforms.json folder or file, ARKit-style capture, or a .ply cloud")
      ->required();
  cmd->add_option("--meters-per-unit", capture.meters_per_unit,
                  "metres per capture unit; default: what the capture states, else 1")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--max-frames", capture.max_frames, "send only the first N frames; 0 = all")
      ->capture_default_str();
  cmd->add_option("--ply", capture.ply_path, "write the cleaned object cloud to this PLY");
  cmd->add_flag("--json", capture.json, "print the response as JSON (proto field names)");
  cmd->add_option("--deadline-ms", capture.deadline_ms)
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  return {cmd, nullptr};
}

int RunCapture(const GraspctlArgs& args, std::ostream& out, std::ostream& err) {
  const CaptureArgs& capture = args.capture;
  Result<CaptureUpload> upload =
      LoadCaptureUpload(capture.path, capture.meters_per_unit, capture.max_frames);
  if (!upload.ok()) return ReportLocalError(upload.error(), err);
  for (const std::string& skipped : upload->skipped) err << "skipped: " << skipped << "\n";
  err << "sending " << upload->source << "\n";

  client::GraspdClient client(ClientOptionsFor(args));
  client::CallOptions call;
  call.deadline = std::chrono::milliseconds(capture.deadline_ms);
  ProgressBar bar(err, isatty(STDERR_FILENO) == 1);
  std::uint64_t sent = 0, total = 0;
  graspd::v1::ReconstructCaptureResponse response;
  const grpc::Status status = client.ReconstructCapture(
      upload->header, upload->frames, upload->cloud_ply,
      [&](std::uint64_t done, std::uint64_t all) {
        sent = done;
        total = all;
        bar.Update(done, all);
      },
      &response, call);
  bar.Finish(sent, total);
  if (!status.ok()) return ReportRpcError(status, err);
  out << (capture.json ? CaptureResponseToJson(response) + "\n" : CaptureResponseSummary(response));
  if (!capture.ply_path.empty()) {
    if (MaybeError e = WriteCaptureCloudPly(response, capture.ply_path)) {
      return ReportLocalError(*e, err);
    }
  }
  return kExitOk;
}

}  // namespace graspd::graspctl

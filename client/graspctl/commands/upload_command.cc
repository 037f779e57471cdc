#include "client/graspctl/commands/upload_command.h"

#include <unistd.h>
#include <CLI/CLI.hpp>

#include "client/graspctl/commands.h"
#include "client/graspctl/progress_bar.h"
#include "client/graspd_client.h"
#include "core/io/cloud_file.h"

namespace graspd::graspctl {

AddedCommand AddUploadCommand(CLI::App& app, GraspctlArgs& args) {
  UploadArgs& upload = args.upload;
  CLI::App* cmd = app.add_subcommand("upload", "upload a PCD/PLY scene to plan on by name");
  cmd->add_option("file", upload.path, "PCD or PLY file")->required();
  cmd->add_option("--name", upload.name, "scene name; the server picks one when omitted");
  cmd->add_option("--deadline-ms", upload.deadline_ms)->capture_default_str();
  return {cmd, nullptr};
}

int RunUpload(const GraspctlArgs& args, std::ostream& out, std::ostream& err) {
  Result<CloudFileFormat> format = CloudFormatFromPath(args.upload.path);
  if (!format.ok()) return ReportLocalError(format.error(), err);
  Result<std::string> bytes = ReadFileToString(args.upload.path);
  if (!bytes.ok()) return ReportLocalError(bytes.error(), err);
  client::GraspdClient client(ClientOptionsFor(args));
  ProgressBar bar(err, isatty(STDERR_FILENO) == 1);
  std::uint64_t sent = 0;
  graspd::v1::UploadSceneResponse response;
  client::CallOptions call;
  call.deadline = std::chrono::milliseconds(args.upload.deadline_ms);
  const grpc::Status status = client.UploadScene(
      args.upload.name, *bytes,
      *format == CloudFileFormat::kPcd ? graspd::v1::CLOUD_FILE_FORMAT_PCD
                                       : graspd::v1::CLOUD_FILE_FORMAT_PLY,
      [&](std::uint64_t done, std::uint64_t total) {
        sent = done;
        bar.Update(done, total);
      },
      &response, call);
  bar.Finish(sent, bytes->size());
  if (!status.ok()) return ReportRpcError(status, err);
  out << response.scene_name() << "\n";
  return kExitOk;
}

}  // namespace graspd::graspctl

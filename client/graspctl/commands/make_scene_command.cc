#include "client/graspctl/commands/make_scene_command.h"

#include <CLI/CLI.hpp>

#include <fstream>

#include "client/graspctl/commands.h"
#include "core/io/cloud_file.h"
#include "core/scene/synthetic_tabletop_scene.h"

namespace graspd::graspctl {

AddedCommand AddMakeSceneCommand(CLI::App& app, GraspctlArgs& args) {
  MakeSceneArgs& make_scene = args.make_scene;
  CLI::App* cmd = app.add_subcommand("make-scene", "write the synthetic tabletop scene");
  cmd->add_option("--out", make_scene.out_path, "output .pcd or .ply")->required();
  cmd->add_option("--seed", make_scene.seed)->capture_default_str();
  return {cmd, nullptr};
}

int RunMakeScene(const GraspctlArgs& args, std::ostream& out, std::ostream& err) {
  TabletopSceneConfig config;
  config.seed = args.make_scene.seed;
  Result<SyntheticTabletopScene> scene = SyntheticTabletopScene::Create(config);
  if (!scene.ok()) return ReportLocalError(scene.error(), err);
  Result<CloudFileFormat> format = CloudFormatFromPath(args.make_scene.out_path);
  if (!format.ok()) return ReportLocalError(format.error(), err);
  const std::string bytes = *format == CloudFileFormat::kPcd
                                ? WritePcd(scene->cloud(), PcdEncoding::kBinary)
                                : WritePly(scene->cloud(), PlyEncoding::kBinaryLittleEndian);
  std::ofstream file(args.make_scene.out_path, std::ios::binary);
  file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!file)
    return ReportLocalError(InvalidArgument(args.make_scene.out_path, "cannot write"), err);
  out << "wrote " << args.make_scene.out_path << ": " << scene->cloud().width << "x"
      << scene->cloud().height << ", " << scene->cloud().CountFinite() << " finite points, "
      << scene->truth().objects.size() << " objects\n";
  return kExitOk;
}

}  // namespace graspd::graspctl

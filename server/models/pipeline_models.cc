#include "server/models/pipeline_models.h"

namespace graspd::server {

Result<std::shared_ptr<const PipelineModels>> PipelineModels::Load(const ServerConfig& config) {
  auto models = std::make_shared<PipelineModels>();
  if (!config.detector.model_path.empty()) {
    Result<std::unique_ptr<ObjectDetector>> detector = ObjectDetector::Load(config.detector);
    if (!detector.ok()) return detector.error();
    models->detector = std::move(detector).value();
  }
  if (config.segmentation_table.empty()) {
    models->segmentation_table = ClassMethodTable::BuiltIn();
  } else {
    Result<ClassMethodTable> table = ClassMethodTable::LoadFile(config.segmentation_table);
    if (!table.ok()) {
      Error e = table.error();
      e.field = "segmentation_table" + (e.field.empty() ? "" : ": " + e.field);
      return e;
    }
    models->segmentation_table = std::move(table).value();
  }
  if (!config.generative.model_dir.empty()) {
    Result<std::unique_ptr<DepthGraspPlanner>> net = LoadGenerativePlanner(config.generative);
    if (!net.ok()) return net.error();
    models->generative = std::move(net).value();
  }
  models->analytic = MakeAnalyticDepthPlanner();
  return std::shared_ptr<const PipelineModels>(std::move(models));
}

Result<const ObjectDetector*> RequireDetector(const PipelineModels& models) {
  if (!models.detector) {
    return Error{
        ErrorCode::kFailedPrecondition, "target.class_name",
        "no detector configured (start graspd with --detector-model-path, --detector-config-path "
        "and --detector-names-path)"};
  }
  return models.detector.get();
}

}  // namespace graspd::server

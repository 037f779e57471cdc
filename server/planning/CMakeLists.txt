# GraspPlanningService: PlanGrasps, UploadScene, DeleteScene, BuildObjectModel, TrackGrasp.
find_package(gRPC CONFIG REQUIRED)

graspd_library(graspd_server_planning
  SOURCES plan_grasps_reactor.cc plan_pipelines.cc pipeline_configs.cc target_finder.cc
          object_model_session.cc track_grasp_session.cc upload_scene_reactor.cc
          delete_scene.cc grasp_planning_service.cc
  PUBLIC_DEPS graspd_core_common graspd_core_io graspd_core_detection
              graspd_core_object_segmentation graspd_core_pipeline_detection
              graspd_core_pipeline_generative graspd_core_pipeline_capture graspd_server_calls
              graspd_server_conversion graspd_server_config graspd_server_models
              graspd_server_scene_store graspd_proto gRPC::grpc++
  PRIVATE_DEPS graspd_core_pipeline_tabletop graspd_proto_convert graspd_server_metrics
               graspd_server_security graspd_server_limits)

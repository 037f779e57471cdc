# server/capture: CaptureService (pipeline D) — header and frame validation,
# the client-stream reactor collecting the upload, decoding on the planning
# pool, and the response conversion.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs imgproc)

graspd_library(graspd_server_capture
  SOURCES capture_request.cc capture_upload.cc capture_frame_decoding.cc capture_response.cc
          reconstruct_capture_reactor.cc capture_service.cc
  PUBLIC_DEPS graspd_core_capture_sfm graspd_core_common graspd_proto graspd_core_pipeline_capture graspd_core_capture_files graspd_server_config
              graspd_server_pool graspd_server_logging graspd_server_models graspd_server_limits
              gRPC::grpc++
  PRIVATE_DEPS graspd_proto_convert graspd_core_io graspd_server_conversion graspd_server_calls
               graspd_server_planning opencv_core opencv_imgcodecs opencv_imgproc)
target_include_directories(graspd_server_capture SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

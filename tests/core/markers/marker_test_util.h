#pragma once
// Shared set-up for the marker tests: OpenCV's tutorial camera and photos.

#include <string>

#include <gtest/gtest.h>

#include "core/markers/aruco_marker_tracker.h"
#include "tests/support/test_data.h"

namespace graspd::testing {

inline std::filesystem::path ArucoData(const std::string& name) {
  return DataPath("aruco/opencv_contrib/" + name);
}

// tutorial_camera_params.yml, which lacks the size, at its photos' 640x480.
inline CameraModel TutorialCamera() {
  Result<CameraModel> r =
      ReadOpenCvCameraYaml(ReadFileBytes(ArucoData("tutorial_camera_params.yml")));
  EXPECT_TRUE(r.ok()) << r.error().ToString();
  CameraModel camera = r.ok() ? *r : CameraModel{};
  camera.width_px = 640;
  camera.height_px = 480;
  return camera;
}

inline GrayImage ReadGray(const std::string& name) {
  Result<GrayImage> r = DecodeGrayImage(ReadFileBytes(ArucoData(name)), name);
  EXPECT_TRUE(r.ok()) << r.error().ToString();
  return r.ok() ? *r : GrayImage{};
}

}  // namespace graspd::testing

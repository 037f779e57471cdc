#pragma once
// The real TUM desk RGB-D frame and the shared Yolo-Fastest XL detector, for
// the tests of pipeline B (core/pipelines/detection).

#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "core/detection/object_detector.h"
#include "core/io/rgbd_image.h"
#include "core/object_segmentation/class_method_table.h"
#include "core/pipelines/detection/detection_pipeline.h"
#include "tests/support/test_data.h"

namespace graspd {

using testing::DataPath;

class TumDeskTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto dir = DataPath("detector/yolo-fastest-1.1");
    GRASPD_REQUIRE_DATA(dir / "yolo-fastest-1.1-xl.weights");
    GRASPD_REQUIRE_DATA(DataPath("rgbd/open3d/TUM_depth.png"));
    DetectorConfig config;
    config.model_path = (dir / "yolo-fastest-1.1-xl.weights").string();
    config.config_path = (dir / "yolo-fastest-1.1-xl.cfg").string();
    config.names_path = (dir / "coco.names").string();
    Result<std::unique_ptr<ObjectDetector>> detector = ObjectDetector::Load(config);
    ASSERT_TRUE(detector.ok()) << detector.error().ToString();
    detector_ = std::move(detector).value();
    depth_ = testing::ReadFileBytes(DataPath("rgbd/open3d/TUM_depth.png"));
    color_ = testing::ReadFileBytes(DataPath("rgbd/open3d/TUM_color.png"));
    ImageView depth{0, 0, ImageEncoding::kPng, depth_, 1.0 / 5000.0};
    ImageView color{0, 0, ImageEncoding::kPng, color_, 0.0};
    Result<RgbdImages> images =
        DecodeRgbd(depth, &color, PinholeIntrinsics{640, 480, 525, 525, 319.5, 239.5});
    ASSERT_TRUE(images.ok()) << images.error().ToString();
    images_ = std::move(images).value();
  }
  Result<DetectionPlanResult> Plan(const DetectionPlanRequest& request, int threads) {
    DetectionPlannerConfig config;
    config.threads = threads;
    return DetectionPlanner(*detector_, ClassMethodTable::BuiltIn(), config).Plan(images_, request);
  }
  std::unique_ptr<ObjectDetector> detector_;
  std::string depth_, color_;
  RgbdImages images_;
};

}  // namespace graspd

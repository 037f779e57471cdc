// ObjectModelPipeline (pipeline B over time) on the real TUM desk frame: an
// RGB-D view's target is segmented exactly as the single-frame planner
// segments that target (the support plane below its box, the foreground band,
// its class's method with the same context), and a view builds a model with
// a box and grasps in the world frame.
#include <algorithm>

#include <gtest/gtest.h>

#include "core/detection/labelled_cloud.h"
#include "core/pipelines/detection/detection_pipeline.h"
#include "tests/core/pipelines/detection/tum_desk_fixture.h"

namespace graspd {
namespace {

using ObjectModelPipelineTest = TumDeskTest;

TEST_F(ObjectModelPipelineTest, AViewIsSegmentedAsTheSingleFrameSegmentsItsTarget) {
  DetectionPlanRequest request;
  request.target_class = "bottle";
  Result<DetectionPlanResult> single = Plan(request, 2);
  ASSERT_TRUE(single.ok()) << single.error().ToString();
  ASSERT_EQ(single->object_clouds.size(), 1u);
  const auto bottle = std::find_if(single->detections.begin(), single->detections.end(),
                                   [](const Detection& d) { return d.label == "bottle"; });
  ASSERT_NE(bottle, single->detections.end());

  const ObjectModelPipeline pipeline(ObjectModelConfig{}, DetectionPlannerConfig{}, Gripper{}, 16);
  const SegmentationMethod method = ClassMethodTable::BuiltIn().MethodFor("bottle");
  Result<ObjectSegment> view = pipeline.SegmentTarget(images_, *bottle, method, "view");
  ASSERT_TRUE(view.ok()) << view.error().ToString();
  EXPECT_EQ(SegmentationMethodName(view->method), single->plan.objects[0].segmentation);
  const PointCloud& expected = single->object_clouds[0];
  // How BuildObjectModel segmented before: the whole box, an empty context.
  // The wall and table points in the box change what the method keeps.
  Result<LabelledCloud> whole_box = CutLabelledCloud(BackProjectRgbd(images_), *bottle, 1, "view");
  ASSERT_TRUE(whole_box.ok());
  Result<ObjectSegment> before =
      SegmentObject(whole_box->cloud, method, SegmentationContext{}, SegmentationConfig{}, "view");
  ASSERT_TRUE(before.ok());
  EXPECT_NE(before->points.size(), expected.size());

  ASSERT_EQ(view->points.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    ASSERT_EQ(view->points.points[i], expected.points[i]) << "point " << i;
  }
}

TEST_F(ObjectModelPipelineTest, AViewStartsAModelWithABoxAndGraspsInTheWorldFrame) {
  DetectionPlanRequest request;
  request.target_class = "bottle";
  Result<DetectionPlanResult> single = Plan(request, 2);
  ASSERT_TRUE(single.ok()) << single.error().ToString();
  ObjectModelPipeline pipeline(ObjectModelConfig{}, DetectionPlannerConfig{}, Gripper{}, 4);
  Pose X_WC = Pose::Identity();
  X_WC.translation() = Eigen::Vector3d(1.0, 2.0, 0.5);
  Result<ObjectModelViewResult> added = pipeline.AddView(single->object_clouds[0], X_WC, "view");
  ASSERT_TRUE(added.ok()) << added.error().ToString();
  ASSERT_TRUE(added->seen) << added->reason;
  ASSERT_TRUE(added->update);
  EXPECT_EQ(added->update->status, ViewStatus::kInitialized);
  EXPECT_EQ(added->views_in_model, 1u);
  ASSERT_TRUE(added->box_W);
  // The bottle stood about 1 m in front of the camera; in W it is shifted by X_WC.
  EXPECT_GT(added->box_W->X_FB.translation().x(), 0.5);
  EXPECT_GT(added->model_points, 100u);
  EXPECT_LE(added->grasps_W.size(), 4u);

  Result<ObjectModelViewResult> unseen = pipeline.AddView(PointCloud{}, X_WC, "view");
  ASSERT_TRUE(unseen.ok());
  EXPECT_FALSE(unseen->seen);
  EXPECT_EQ(unseen->reason, "the target was not found in this view");
  EXPECT_EQ(unseen->views_in_model, 1u);
}

}  // namespace
}  // namespace graspd

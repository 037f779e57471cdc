// The network runner: loading against its card, bad models, bad inputs, grasps on real data.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "core/generative/cornell_sample.h"
#include "core/generative/depth_grasp_planner.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

namespace fs = std::filesystem;

const fs::path kModel = testing::DataPath("models/grconvnet3_cornell_rgbd_ch16/model.onnx");

std::string CardText() {
  std::ifstream f(
      graspd::testing::SourcePath("models/grconvnet3_cornell_rgbd_ch16/model_card.yaml"));
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// A scratch folder holding model.onnx (copied or garbage) and a card.
struct ScratchModel {
  fs::path dir;
  explicit ScratchModel(const std::string& name) {
    dir = fs::temp_directory_path() / ("graspd_gen_" + name + std::to_string(::getpid()));
    fs::create_directories(dir);
  }
  ~ScratchModel() { fs::remove_all(dir); }
  void Write(const std::string& file, const std::string& text) const {
    std::ofstream(dir / file, std::ios::binary) << text;
  }
  GenerativeModelSpec Spec() const { return GenerativeModelSpec{dir.string(), "", 1}; }
};

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

void ExpectPrecondition(const GenerativeModelSpec& spec, const std::string& field,
                        const std::string& in_message) {
  auto p = LoadGenerativePlanner(spec);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error().code, ErrorCode::kFailedPrecondition);
  EXPECT_EQ(p.error().field, field);
  EXPECT_NE(p.error().message.find(in_message), std::string::npos) << p.error().message;
}

TEST(GenerativePlannerTest, MissingOrCorruptModelIsFailedPrecondition) {
  ScratchModel m("corrupt");
  ExpectPrecondition(m.Spec(), "generative.card_path", "cannot read");
  m.Write("model_card.yaml", CardText());
  ExpectPrecondition(m.Spec(), "generative.model_dir", "cannot read");
  m.Write("model.onnx", "this is not an onnx protobuf at all");
  ExpectPrecondition(m.Spec(), "generative.model_dir", "not a loadable ONNX model");
  m.Write("model_card.yaml", "name: [unclosed");
  ExpectPrecondition(m.Spec(), "generative.card_path", "YAML");
  m.Write("model_card.yaml", Replace(CardText(), "width: 224", "width: -3"));
  ExpectPrecondition(m.Spec(), "generative.card_path", "input.width");
}

TEST(GenerativePlannerTest, CardThatDoesNotMatchTheModelNamesTheKey) {
  GRASPD_REQUIRE_DATA(kModel);
  ScratchModel m("mismatch");
  fs::copy_file(kModel, m.dir / "model.onnx");
  m.Write("model_card.yaml", Replace(CardText(), "quality: pos", "quality: posx"));
  ExpectPrecondition(m.Spec(), "generative.card_path", "outputs.quality");
  m.Write("model_card.yaml", Replace(CardText(), "  name: input", "  name: depth_in"));
  ExpectPrecondition(m.Spec(), "generative.card_path", "input.name");
  m.Write("model_card.yaml", Replace(CardText(), "[depth, red, green, blue]", "[depth]"));
  ExpectPrecondition(m.Spec(), "generative.card_path", "input.channels");
}

// One planner and sample for the whole suite: loading runs a dry forward pass.
class LoadedPlannerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!fs::exists(kModel) || !fs::exists(testing::DataPath("cornell/pcd0100cpos.txt"))) return;
    GenerativeModelSpec spec{
        kModel.parent_path().string(),
        graspd::testing::SourcePath("models/grconvnet3_cornell_rgbd_ch16/model_card.yaml"), 2};
    auto p = LoadGenerativePlanner(spec);
    if (p.ok()) planner_ = std::move(*p).release();
    auto s = LoadCornellSample(testing::DataPath("cornell").string(), "pcd0100");
    if (s.ok()) sample_ = new CornellSample(std::move(*s));
  }
  static void TearDownTestSuite() {
    delete planner_;
    delete sample_;
    planner_ = nullptr;
    sample_ = nullptr;
  }
  void SetUp() override {
    GRASPD_REQUIRE_DATA(kModel);
    GRASPD_REQUIRE_DATA(testing::DataPath("cornell/pcd0100cpos.txt"));
    ASSERT_NE(planner_, nullptr);
    ASSERT_NE(sample_, nullptr);
  }
  DepthPlanRequest Request() const {
    DepthPlanRequest r;
    r.depth = &sample_->images.depth;
    r.color = &*sample_->images.color;
    r.intrinsics = sample_->images.intrinsics;
    r.crop_center_px = MeanOfVertices(sample_->positives);
    r.gripper.max_opening_m = 1.0;
    return r;
  }
  void ExpectInvalid(const DepthPlanRequest& r, const std::string& field) const {
    auto res = planner_->Plan(r);
    ASSERT_FALSE(res.ok());
    EXPECT_EQ(res.error().code, ErrorCode::kInvalidArgument);
    EXPECT_EQ(res.error().field, field) << res.error().ToString();
  }
  static DepthGraspPlanner* planner_;
  static CornellSample* sample_;
};
DepthGraspPlanner* LoadedPlannerTest::planner_ = nullptr;
CornellSample* LoadedPlannerTest::sample_ = nullptr;

TEST_F(LoadedPlannerTest, PlansImageAndCameraFrameGrasps) {
  EXPECT_EQ(planner_->name(), "generative:grconvnet3_cornell_rgbd_ch16");
  auto res = planner_->Plan(Request());
  ASSERT_TRUE(res.ok()) << res.error().ToString();
  ASSERT_FALSE(res->grasps_C.empty()) << res->reason;
  const Grasp& g = res->grasps_C.front();
  ASSERT_TRUE(g.image_grasp);
  EXPECT_TRUE(MatchesAnyRectangle(RectangleFromImageGrasp(*g.image_grasp), sample_->positives));
  // Top-down along the optical axis, at the surface's depth, opening from the width.
  EXPECT_NEAR(g.X_FG.linear().col(2).z(), 1.0, 1e-9);
  const double z = g.X_FG.translation().z();
  EXPECT_GT(z, 0.5);
  EXPECT_LT(z, 2.0);
  EXPECT_NEAR(g.opening_m, g.image_grasp->width_px * z / 525.0, 0.01);
  EXPECT_GT(g.score, 0.2);
  ASSERT_GE(res->timings.size(), 3u);
  EXPECT_EQ(res->timings[1].stage, "forward");
}

TEST_F(LoadedPlannerTest, WholeImageMaskedToTargetBox) {
  // A 320x240 window of the sample as the whole image (keeps the first
  // forward pass at a new size short).
  const int x0 = 160, y0 = 120, w = 320, h = 240;
  DepthImage depth;
  ColorImage colour;
  depth.width_px = colour.width_px = w;
  depth.height_px = colour.height_px = h;
  for (int v = y0; v < y0 + h; ++v) {
    for (int u = x0; u < x0 + w; ++u) {
      depth.depth_m.push_back(sample_->images.depth.at(u, v));
      for (int c = 0; c < 3; ++c)
        colour.rgb.push_back(sample_->images.color->rgb[(v * 640 + u) * 3 + c]);
    }
  }
  DepthPlanRequest r;
  r.depth = &depth;
  r.color = &colour;
  r.intrinsics = PinholeIntrinsics{320, 240, 525, 525, 319.5 - x0, 239.5 - y0};
  r.gripper.max_opening_m = 1.0;
  r.target_box = ImageBox{70, 100, 120, 140};
  r.max_grasps = 3;
  auto res = planner_->Plan(r);
  ASSERT_TRUE(res.ok()) << res.error().ToString();
  ASSERT_FALSE(res->grasps_C.empty()) << res->reason;
  for (const Grasp& g : res->grasps_C) {
    EXPECT_TRUE(r.target_box->Contains(static_cast<int>(g.image_grasp->center_u_px),
                                       static_cast<int>(g.image_grasp->center_v_px)));
  }
  // The object (a Cornell positive, moved into the window) is still grasped.
  std::vector<GraspRectangle> moved = sample_->positives;
  for (GraspRectangle& rect : moved) {
    for (Eigen::Vector2d& c : rect.corners_px) c -= Eigen::Vector2d(x0, y0);
  }
  EXPECT_TRUE(
      MatchesAnyRectangle(RectangleFromImageGrasp(*res->grasps_C.front().image_grasp), moved));
}

TEST_F(LoadedPlannerTest, BadDepthIsInvalidArgument) {
  DepthPlanRequest r = Request();
  DepthImage zeros = sample_->images.depth;
  std::fill(zeros.depth_m.begin(), zeros.depth_m.end(), 0.0f);
  r.depth = &zeros;
  ExpectInvalid(r, "rgbd.depth");
  DepthImage millimetres = sample_->images.depth;
  for (float& z : millimetres.depth_m) z *= 1000.0f;
  r.depth = &millimetres;
  ExpectInvalid(r, "rgbd.depth");
  DepthImage short_image = sample_->images.depth;
  short_image.depth_m.resize(100);
  r.depth = &short_image;
  ExpectInvalid(r, "rgbd.depth");
  r = Request();
  r.intrinsics.width_px = 320;
  ExpectInvalid(r, "rgbd.depth");
  r = Request();
  r.depth = nullptr;
  ExpectInvalid(r, "rgbd.depth");
}

TEST_F(LoadedPlannerTest, BadColourAndBoxAreInvalidArgument) {
  DepthPlanRequest r = Request();
  r.color = nullptr;
  ExpectInvalid(r, "rgbd.color");
  ColorImage small = *sample_->images.color;
  small.width_px = 320;
  r = Request();
  r.color = &small;
  ExpectInvalid(r, "rgbd.color");
  r = Request();
  r.target_box = ImageBox{700, 10, 20, 20};
  ExpectInvalid(r, "target.image_box");
  r.target_box = ImageBox{10, 10, 0, 20};
  ExpectInvalid(r, "target.image_box");
  r = Request();
  r.crop_size_px = -1;
  ExpectInvalid(r, "crop_size_px");
}

TEST_F(LoadedPlannerTest, ConcurrentPlansAgree) {
  const DepthPlanRequest r = Request();
  std::vector<ImageGrasp> best(3);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < best.size(); ++i) {
    threads.emplace_back([&, i] {
      auto res = planner_->Plan(r);
      if (res.ok() && !res->grasps_C.empty()) best[i] = *res->grasps_C.front().image_grasp;
    });
  }
  for (std::thread& t : threads) t.join();
  for (const ImageGrasp& g : best) {
    EXPECT_GT(g.width_px, 0);
    EXPECT_DOUBLE_EQ(g.center_u_px, best[0].center_u_px);
    EXPECT_DOUBLE_EQ(g.angle_rad, best[0].angle_rad);
  }
}

TEST_F(LoadedPlannerTest, StopTokenIsHonoured) {
  StopToken stop([] { return std::optional<ErrorCode>(ErrorCode::kCancelled); });
  auto res = planner_->Plan(Request(), stop);
  ASSERT_FALSE(res.ok());
  EXPECT_EQ(res.error().code, ErrorCode::kCancelled);
}

}  // namespace
}  // namespace graspd

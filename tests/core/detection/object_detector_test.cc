// ObjectDetector on the shared Yolo-Fastest v1.1 models: real detections on
// the TUM RGB-D frame and darknet's dog photo, resize vs letterbox, and the
// load/detect errors (missing, corrupt and mismatched files, a non-detector
// ONNX network, malformed images).
#include "core/detection/object_detector.h"

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "core/io/rgbd_image.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

using ::graspd::testing::DataPath;
using ::graspd::testing::ReadFileBytes;

const std::string kModelDir = "detector/yolo-fastest-1.1/";

DetectorConfig Config(const std::string& variant) {
  DetectorConfig c;
  c.model_path = DataPath(kModelDir + variant + ".weights").string();
  c.config_path = DataPath(kModelDir + variant + ".cfg").string();
  c.names_path = DataPath(kModelDir + "coco.names").string();
  return c;
}
DetectorConfig Xl() { return Config("yolo-fastest-1.1-xl"); }
DetectorConfig Regular() { return Config("yolo-fastest-1.1"); }

// Colour decoded through graspd's own RGB-D decoder (a zero raw depth of the
// same size stands in for the depth image it requires).
ColorImage LoadColor(const std::string& relative, ImageEncoding encoding, std::uint32_t width,
                     std::uint32_t height) {
  const std::string bytes = ReadFileBytes(DataPath(relative));
  const std::string zeros(std::size_t{width} * height * 2, '\0');
  const ImageView depth{width, height, ImageEncoding::kDepthU16, zeros};
  const ImageView color{0, 0, encoding, bytes};
  PinholeIntrinsics k{width, height, 525.0, 525.0, width / 2.0, height / 2.0};
  auto images = DecodeRgbd(depth, &color, k);
  EXPECT_TRUE(images.ok()) << images.error().ToString();
  if (!images.ok() || !images->color) return {};
  return *images->color;
}
ColorImage TumColor() {
  return LoadColor("rgbd/open3d/TUM_color.png", ImageEncoding::kPng, 640, 480);
}
ColorImage DogColor() {
  return LoadColor("detector/test_images/dog.jpg", ImageEncoding::kJpeg, 768, 576);
}

std::unique_ptr<ObjectDetector> MustLoad(const DetectorConfig& c) {
  auto d = ObjectDetector::Load(c);
  EXPECT_TRUE(d.ok()) << d.error().ToString();
  return d.ok() ? std::move(d).value() : nullptr;
}

std::vector<Detection> MustDetect(const ObjectDetector& d, const ColorImage& image) {
  auto r = d.Detect(image);
  EXPECT_TRUE(r.ok()) << r.error().ToString();
  return r.ok() ? r.value() : std::vector<Detection>{};
}

std::string Describe(const std::vector<Detection>& ds) {
  std::string s;
  for (const Detection& d : ds) {
    s += d.label + " " + std::to_string(d.confidence) + " [" + std::to_string(d.box.x) + "," +
         std::to_string(d.box.y) + " " + std::to_string(d.box.width) + "x" +
         std::to_string(d.box.height) + "]\n";
  }
  return s;
}

std::vector<Detection> WithLabel(const std::vector<Detection>& ds, const std::string& label,
                                 float min_confidence) {
  std::vector<Detection> out;
  std::copy_if(ds.begin(), ds.end(), std::back_inserter(out), [&](const Detection& d) {
    return d.label == label && d.confidence > min_confidence;
  });
  return out;
}

double Iou(const ImageBox& a, const ImageBox& b) {
  const int x0 = std::max(a.x, b.x), y0 = std::max(a.y, b.y);
  const int x1 = std::min(a.x + a.width, b.x + b.width);
  const int y1 = std::min(a.y + a.height, b.y + b.height);
  const double inter = std::max(0, x1 - x0) * std::max(0, y1 - y0);
  return inter / (a.width * a.height + b.width * b.height - inter);
}

void ExpectWellFormed(const std::vector<Detection>& ds, const ColorImage& image) {
  for (std::size_t i = 0; i < ds.size(); ++i) {
    const Detection& d = ds[i];
    EXPECT_GT(d.box.width, 0);
    EXPECT_GT(d.box.height, 0);
    EXPECT_GE(d.box.x, 0);
    EXPECT_GE(d.box.y, 0);
    EXPECT_LE(d.box.x + d.box.width, static_cast<int>(image.width_px));
    EXPECT_LE(d.box.y + d.box.height, static_cast<int>(image.height_px));
    EXPECT_GT(d.confidence, 0.0f);
    EXPECT_LE(d.confidence, 1.0f);
    if (i > 0) {
      EXPECT_GE(ds[i - 1].confidence, d.confidence);
    }
  }
}

std::size_t CountNear(const std::vector<Detection>& ds, const Detection& d, double min_iou) {
  return static_cast<std::size_t>(std::count_if(ds.begin(), ds.end(), [&](const Detection& o) {
    return o.label == d.label && Iou(o.box, d.box) > min_iou;
  }));
}

// A scratch directory per test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("graspd_detector_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string Write(const std::string& name, const std::string& bytes) const {
    const auto p = path_ / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p.string();
  }

 private:
  std::filesystem::path path_;
};

#define REQUIRE_DETECTOR_DATA()                                             \
  GRASPD_REQUIRE_DATA(DataPath(kModelDir + "yolo-fastest-1.1-xl.weights")); \
  GRASPD_REQUIRE_DATA(DataPath(kModelDir + "yolo-fastest-1.1.weights"));    \
  GRASPD_REQUIRE_DATA(DataPath(kModelDir + "coco.names"))

TEST(ObjectDetectorTest, XlFindsChairsAndBottlesOnTumAboveHalfConfidence) {
  REQUIRE_DETECTOR_DATA();
  GRASPD_REQUIRE_DATA(DataPath("rgbd/open3d/TUM_color.png"));
  const auto detector = MustLoad(Xl());
  ASSERT_NE(detector, nullptr);
  const ColorImage image = TumColor();
  const auto ds = MustDetect(*detector, image);
  SCOPED_TRACE(Describe(ds));
  ExpectWellFormed(ds, image);
  // Two chairs (the one at the lower left, the one at the right) and the
  // bottles on the desk.
  EXPECT_GE(WithLabel(ds, "chair", 0.5f).size(), 2u);
  EXPECT_GE(WithLabel(ds, "bottle", 0.5f).size(), 3u);
  EXPECT_EQ(ds.front().label, "chair");
  EXPECT_LT(ds.front().box.x + ds.front().box.width / 2, 320);
  EXPECT_GT(ds.front().box.y + ds.front().box.height / 2, 240);
}

// The regular (smaller) model sees the same bottles and chairs only weakly:
// measured 0.27-0.43 for bottles and 0.29-0.33 for chairs, and its most
// confident box (0.54) is a false "person" on the right chair.
TEST(ObjectDetectorTest, RegularFindsChairsAndBottlesOnTumOnlyWeakly) {
  REQUIRE_DETECTOR_DATA();
  GRASPD_REQUIRE_DATA(DataPath("rgbd/open3d/TUM_color.png"));
  const auto detector = MustLoad(Regular());
  ASSERT_NE(detector, nullptr);
  const ColorImage image = TumColor();
  const auto ds = MustDetect(*detector, image);
  SCOPED_TRACE(Describe(ds));
  ExpectWellFormed(ds, image);
  EXPECT_GE(WithLabel(ds, "bottle", 0.25f).size(), 3u);
  EXPECT_GE(WithLabel(ds, "chair", 0.25f).size(), 1u);
  EXPECT_TRUE(WithLabel(ds, "bottle", 0.5f).empty());
  EXPECT_TRUE(WithLabel(ds, "chair", 0.5f).empty());
}

TEST(ObjectDetectorTest, XlFindsDogBicycleAndCarOnDarknetSample) {
  REQUIRE_DETECTOR_DATA();
  GRASPD_REQUIRE_DATA(DataPath("detector/test_images/dog.jpg"));
  const auto detector = MustLoad(Xl());
  ASSERT_NE(detector, nullptr);
  const ColorImage image = DogColor();
  const auto ds = MustDetect(*detector, image);
  SCOPED_TRACE(Describe(ds));
  ExpectWellFormed(ds, image);
  const auto dog = WithLabel(ds, "dog", 0.9f);
  const auto bicycle = WithLabel(ds, "bicycle", 0.8f);
  const auto car = WithLabel(ds, "car", 0.8f);
  ASSERT_EQ(dog.size(), 1u);
  ASSERT_EQ(bicycle.size(), 1u);
  ASSERT_EQ(car.size(), 1u);
  // Dog at the lower left, car at the upper right, bicycle across the middle.
  EXPECT_TRUE(dog[0].box.Contains(250, 400));
  EXPECT_TRUE(car[0].box.Contains(560, 120));
  EXPECT_TRUE(bicycle[0].box.Contains(384, 300));
  EXPECT_EQ(ds[0].label, "dog");
}

TEST(ObjectDetectorTest, RegularFindsDogBicycleAndCarOnDarknetSample) {
  REQUIRE_DETECTOR_DATA();
  GRASPD_REQUIRE_DATA(DataPath("detector/test_images/dog.jpg"));
  const auto detector = MustLoad(Regular());
  ASSERT_NE(detector, nullptr);
  const auto ds = MustDetect(*detector, DogColor());
  SCOPED_TRACE(Describe(ds));
  EXPECT_FALSE(WithLabel(ds, "car", 0.8f).empty());
  EXPECT_FALSE(WithLabel(ds, "dog", 0.5f).empty());
  EXPECT_FALSE(WithLabel(ds, "bicycle", 0.5f).empty());
}

// Letterboxing changes the network's view (aspect kept, grey bars), so the
// scores move, but every confident object of the resized pass is found at
// nearly the same place in the image.
TEST(ObjectDetectorTest, LetterboxAndResizeFindTheSameObjects) {
  REQUIRE_DETECTOR_DATA();
  GRASPD_REQUIRE_DATA(DataPath("rgbd/open3d/TUM_color.png"));
  GRASPD_REQUIRE_DATA(DataPath("detector/test_images/dog.jpg"));
  const auto resize = MustLoad(Xl());
  DetectorConfig letterbox_config = Xl();
  letterbox_config.letterbox = true;
  const auto letterbox = MustLoad(letterbox_config);
  ASSERT_NE(resize, nullptr);
  ASSERT_NE(letterbox, nullptr);
  for (const ColorImage& image : {TumColor(), DogColor()}) {
    const auto a = MustDetect(*resize, image);
    const auto b = MustDetect(*letterbox, image);
    SCOPED_TRACE("resize:\n" + Describe(a) + "letterbox:\n" + Describe(b));
    ExpectWellFormed(b, image);
    std::size_t confident = 0;
    for (const Detection& d : a) {
      if (d.confidence < 0.5f) continue;
      ++confident;
      EXPECT_GE(CountNear(b, d, 0.5), 1u) << d.label << " " << d.confidence;
    }
    EXPECT_GE(confident, 3u);
  }
}

TEST(ObjectDetectorTest, ThresholdsFilterAndNmsLeavesNoSameClassOverlap) {
  REQUIRE_DETECTOR_DATA();
  GRASPD_REQUIRE_DATA(DataPath("rgbd/open3d/TUM_color.png"));
  DetectorConfig strict = Xl();
  strict.confidence_threshold = 0.8f;
  const auto detector = MustLoad(strict);
  ASSERT_NE(detector, nullptr);
  const auto ds = MustDetect(*detector, TumColor());
  ASSERT_FALSE(ds.empty());
  for (const Detection& d : ds) EXPECT_GE(d.confidence, 0.8f);

  DetectorConfig loose = Xl();
  loose.confidence_threshold = 0.0f;  // darknet's region layer still drops < 0.2
  const auto all = MustDetect(*MustLoad(loose), TumColor());
  SCOPED_TRACE(Describe(all));
  EXPECT_GT(all.size(), ds.size());
  for (const Detection& d : all) EXPECT_GE(d.confidence, 0.2f);
  for (std::size_t i = 0; i < all.size(); ++i) {
    for (std::size_t j = i + 1; j < all.size(); ++j) {
      if (all[i].class_id == all[j].class_id) {
        EXPECT_LE(Iou(all[i].box, all[j].box), 0.45 + 1e-6) << all[i].label;
      }
    }
  }
}

TEST(ObjectDetectorTest, ReportsClassNamesAndResolvedInputSize) {
  REQUIRE_DETECTOR_DATA();
  const auto detector = MustLoad(Regular());
  ASSERT_NE(detector, nullptr);
  ASSERT_EQ(detector->class_names().size(), 80u);
  EXPECT_EQ(detector->class_names()[0], "person");
  EXPECT_EQ(detector->ClassId("bottle"), 39);
  EXPECT_EQ(detector->ClassId("chair"), 56);
  EXPECT_EQ(detector->ClassId("Bottle"), std::nullopt);
  EXPECT_EQ(detector->config().input_width_px, 320);
  EXPECT_EQ(detector->config().input_height_px, 320);
}

TEST(ObjectDetectorTest, ExplicitInputSizeOverridesTheCfg) {
  REQUIRE_DETECTOR_DATA();
  GRASPD_REQUIRE_DATA(DataPath("detector/test_images/dog.jpg"));
  DetectorConfig c = Xl();
  c.input_width_px = 416;
  c.input_height_px = 320;
  const auto detector = MustLoad(c);
  ASSERT_NE(detector, nullptr);
  EXPECT_EQ(detector->config().input_width_px, 416);
  const auto ds = MustDetect(*detector, DogColor());
  SCOPED_TRACE(Describe(ds));
  EXPECT_FALSE(WithLabel(ds, "dog", 0.5f).empty());
}

TEST(ObjectDetectorTest, ConcurrentDetectsMatchSerialOnes) {
  REQUIRE_DETECTOR_DATA();
  GRASPD_REQUIRE_DATA(DataPath("detector/test_images/dog.jpg"));
  const auto detector = MustLoad(Xl());
  ASSERT_NE(detector, nullptr);
  const ColorImage image = DogColor();
  const std::string serial = Describe(MustDetect(*detector, image));
  std::vector<std::string> results(4);
  std::vector<std::thread> threads;
  for (auto& r : results) {
    threads.emplace_back([&] { r = Describe(detector->Detect(image).value()); });
  }
  for (auto& t : threads) t.join();
  for (const auto& r : results) EXPECT_EQ(r, serial);
}

void ExpectLoadError(const DetectorConfig& c, ErrorCode code, const std::string& field,
                     const std::string& fragment) {
  SCOPED_TRACE(c.model_path + " / " + c.config_path + " / " + c.names_path);
  const auto d = ObjectDetector::Load(c);
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.error().code, code) << d.error().ToString();
  EXPECT_EQ(d.error().field, field) << d.error().ToString();
  EXPECT_NE(d.error().message.find(fragment), std::string::npos) << d.error().ToString();
}

TEST(ObjectDetectorTest, MissingFilesAreFailedPreconditionNamingTheField) {
  REQUIRE_DETECTOR_DATA();
  DetectorConfig c = Xl();
  c.model_path += ".missing";
  ExpectLoadError(c, ErrorCode::kFailedPrecondition, "detector.model_path", "does not exist");
  c = Xl();
  c.config_path = "/nonexistent/yolo.cfg";
  ExpectLoadError(c, ErrorCode::kFailedPrecondition, "detector.config_path", "does not exist");
  c.config_path.clear();
  ExpectLoadError(c, ErrorCode::kFailedPrecondition, "detector.config_path", ".cfg");
  c = Xl();
  c.names_path = "/nonexistent/coco.names";
  ExpectLoadError(c, ErrorCode::kFailedPrecondition, "detector.names_path", "does not exist");
  c = Xl();
  c.model_path.clear();
  ExpectLoadError(c, ErrorCode::kFailedPrecondition, "detector.model_path", "no model");
}

TEST(ObjectDetectorTest, CorruptWeightsAreFailedPrecondition) {
  REQUIRE_DETECTOR_DATA();
  const TempDir dir;
  std::mt19937 rng(7);
  std::string noise(4096, '\0');
  for (char& ch : noise) ch = static_cast<char>(rng());
  DetectorConfig c = Xl();
  c.model_path = dir.Write("noise.weights", noise);
  ExpectLoadError(c, ErrorCode::kFailedPrecondition, "detector.model_path", "");
  // A real file cut in half: the header is valid, the weights run out.
  const std::string real = ReadFileBytes(Xl().model_path);
  c.model_path = dir.Write("half.weights", real.substr(0, real.size() / 2));
  ExpectLoadError(c, ErrorCode::kFailedPrecondition, "detector.model_path", "truncated");
  // Weights of the other variant: OpenCV reads them without complaint.
  c = Xl();
  c.model_path = Regular().model_path;
  ExpectLoadError(c, ErrorCode::kFailedPrecondition, "detector.model_path", "another .cfg");
  c.model_path = dir.Write("tiny.weights", "abc");
  ExpectLoadError(c, ErrorCode::kFailedPrecondition, "detector.model_path", "");
  // A config that is not darknet at all.
  c = Xl();
  c.config_path = dir.Write("bad.cfg", "this is not a darknet config\n");
  ExpectLoadError(c, ErrorCode::kFailedPrecondition, "detector.config_path", "[net]");
}

TEST(ObjectDetectorTest, NamesCountMustMatchTheNetworkClasses) {
  REQUIRE_DETECTOR_DATA();
  const TempDir dir;
  std::string names = ReadFileBytes(Xl().names_path);
  names = names.substr(0, names.rfind('\n', names.size() - 2) + 1);  // drop the last class
  DetectorConfig c = Xl();
  c.names_path = dir.Write("79.names", names);
  ExpectLoadError(c, ErrorCode::kFailedPrecondition, "detector.names_path", "79 class names");
  c.names_path = dir.Write("empty.names", "\n\n");
  ExpectLoadError(c, ErrorCode::kFailedPrecondition, "detector.names_path", "no class names");
  c.names_path = dir.Write("gap.names", "person\n\nbicycle\n");
  ExpectLoadError(c, ErrorCode::kFailedPrecondition, "detector.names_path", "blank line");
}

TEST(ObjectDetectorTest, OnnxNetworkThatIsNotADetectorIsFailedPrecondition) {
  REQUIRE_DETECTOR_DATA();
  const auto onnx = DataPath("models/grconvnet3_cornell_rgbd_ch16/model.onnx");
  GRASPD_REQUIRE_DATA(onnx);
  DetectorConfig c;
  c.model_path = onnx.string();
  c.names_path = Xl().names_path;
  const auto d = ObjectDetector::Load(c);
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.error().code, ErrorCode::kFailedPrecondition);
  EXPECT_EQ(d.error().field, "detector.model_path");
  SCOPED_TRACE(d.error().ToString());
  EXPECT_NE(d.error().message.find(onnx.string()), std::string::npos);
}

// Protobuf wire format, just enough for a one-node ONNX model.
std::string Varint(std::uint64_t v) {
  std::string out;
  do {
    out.push_back(static_cast<char>((v & 0x7f) | (v > 0x7f ? 0x80 : 0)));
    v >>= 7;
  } while (v != 0);
  return out;
}
std::string IntField(int field, std::uint64_t v) {
  return Varint(static_cast<std::uint64_t>(field) << 3) + Varint(v);
}
std::string BytesField(int field, const std::string& bytes) {
  return Varint((static_cast<std::uint64_t>(field) << 3) | 2) + Varint(bytes.size()) + bytes;
}
std::string FloatTensorInfo(const std::string& name, const std::vector<int>& dims) {
  std::string shape;
  for (const int d : dims) shape += BytesField(1, IntField(1, static_cast<std::uint64_t>(d)));
  const std::string tensor = IntField(1, 1) + BytesField(2, shape);  // FLOAT, shape
  return BytesField(1, name) + BytesField(2, BytesField(1, tensor));
}
// ONNX model y = Relu(x) on a 1x3x320x320 input: runs on an image, but its
// output is an image too, not YOLO rows.
std::string ReluOnnxModel() {
  const std::string node = BytesField(1, "x") + BytesField(2, "y") + BytesField(4, "Relu");
  const std::string graph = BytesField(1, node) + BytesField(2, "relu") +
                            BytesField(11, FloatTensorInfo("x", {1, 3, 320, 320})) +
                            BytesField(12, FloatTensorInfo("y", {1, 3, 320, 320}));
  return IntField(1, 7) + BytesField(7, graph) + BytesField(8, IntField(2, 11));
}

TEST(ObjectDetectorTest, OnnxNetworkWhoseOutputIsNotYoloRowsIsFailedPrecondition) {
  REQUIRE_DETECTOR_DATA();
  const TempDir dir;
  DetectorConfig c;
  c.model_path = dir.Write("relu.onnx", ReluOnnxModel());
  c.names_path = Xl().names_path;
  ExpectLoadError(c, ErrorCode::kFailedPrecondition, "detector.model_path",
                  "has shape 1x3x320x320; a YOLO detector outputs float rows");
}

// ONNX model y = Reshape(x, [1, -1, 6]): every 6 input values become one
// YOLO row (cx, cy, w, h, objectness, one class) in network fractions, so a
// uniform image gives identical rows with a known box and confidence.
std::string ReshapeOnnxModel() {
  std::string shape_values;
  for (const std::int64_t v : {std::int64_t{1}, std::int64_t{-1}, std::int64_t{6}}) {
    shape_values += Varint(static_cast<std::uint64_t>(v));
  }
  const std::string shape = IntField(1, 3) + IntField(2, 7) /* INT64 */ +
                            BytesField(7, shape_values) + BytesField(8, "shape");
  const std::string node =
      BytesField(1, "x") + BytesField(1, "shape") + BytesField(2, "y") + BytesField(4, "Reshape");
  const std::string graph = BytesField(1, node) + BytesField(2, "rows") + BytesField(5, shape) +
                            BytesField(11, FloatTensorInfo("x", {1, 3, 320, 320})) +
                            BytesField(12, FloatTensorInfo("y", {1, 51200, 6}));
  return IntField(1, 7) + BytesField(7, graph) + BytesField(8, IntField(2, 11));
}

TEST(ObjectDetectorTest, OnnxRowsAreDecodedWithObjectnessTimesClassScore) {
  const TempDir dir;
  DetectorConfig c;
  c.model_path = dir.Write("rows.onnx", ReshapeOnnxModel());
  c.names_path = dir.Write("one.names", "thing\n");
  const auto detector = MustLoad(c);
  ASSERT_NE(detector, nullptr);
  EXPECT_EQ(detector->config().input_width_px, 320);  // the ONNX default
  // Every value 204/255 = 0.8: box centre and size 0.8 of the network input
  // (x 128..384 px, clipped to 320), confidence 0.8 x 0.8 = 0.64.
  const ColorImage image{64, 48, std::vector<std::uint8_t>(64 * 48 * 3, 204)};
  const auto ds = MustDetect(*detector, image);
  ASSERT_EQ(ds.size(), 1u) << Describe(ds);  // 51200 identical rows, NMS keeps one
  EXPECT_EQ(ds[0].label, "thing");
  EXPECT_NEAR(ds[0].confidence, 0.64f, 1e-5f);
  EXPECT_EQ(ds[0].box.x, 25);  // 128 / 5
  EXPECT_EQ(ds[0].box.y, 19);  // 128 / (320 / 48)
  EXPECT_EQ(ds[0].box.x + ds[0].box.width, 64);
  EXPECT_EQ(ds[0].box.y + ds[0].box.height, 48);

  c.names_path = Xl().names_path;  // 80 names for a 1-class output
  ExpectLoadError(c, ErrorCode::kFailedPrecondition, "detector.names_path", "1 classes");
}

TEST(ObjectDetectorTest, OutOfRangeSettingsAreInvalidArgument) {
  DetectorConfig c = Xl();  // the numbers are checked before any file
  c.confidence_threshold = 1.5f;
  ExpectLoadError(c, ErrorCode::kInvalidArgument, "detector.confidence_threshold", "[0, 1]");
  c = Xl();
  c.nms_iou_threshold = std::numeric_limits<float>::quiet_NaN();
  ExpectLoadError(c, ErrorCode::kInvalidArgument, "detector.nms_iou_threshold", "[0, 1]");
  c = Xl();
  c.input_height_px = -1;
  ExpectLoadError(c, ErrorCode::kInvalidArgument, "detector.input_height_px", "< 0");
  c = Xl();
  c.threads = -2;
  ExpectLoadError(c, ErrorCode::kInvalidArgument, "detector.threads", "< 0");
}

TEST(ObjectDetectorTest, MalformedImagesAreInvalidArgumentNamingTheField) {
  REQUIRE_DETECTOR_DATA();
  const auto detector = MustLoad(Regular());
  ASSERT_NE(detector, nullptr);
  const auto empty = detector->Detect(ColorImage{});
  ASSERT_FALSE(empty.ok());
  EXPECT_EQ(empty.error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(empty.error().field, "color");
  EXPECT_NE(empty.error().message.find("empty"), std::string::npos);

  ColorImage short_buffer{64, 48, std::vector<std::uint8_t>(64 * 48 * 3 - 1)};
  const auto mismatch = detector->Detect(short_buffer, "scene.color");
  ASSERT_FALSE(mismatch.ok());
  EXPECT_EQ(mismatch.error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(mismatch.error().field, "scene.color");
  EXPECT_NE(mismatch.error().message.find("9216"), std::string::npos) << mismatch.error().message;

  const ColorImage huge{1u << 20, 1u << 20, {}};
  EXPECT_FALSE(detector->Detect(huge).ok());

  // A tiny but valid image runs and finds nothing.
  const ColorImage grey{8, 4, std::vector<std::uint8_t>(8 * 4 * 3, 128)};
  const auto none = detector->Detect(grey);
  ASSERT_TRUE(none.ok()) << none.error().ToString();
  EXPECT_TRUE(none->empty());
}

}  // namespace
}  // namespace graspd

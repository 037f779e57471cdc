// The network runner: LoadGenerativePlanner (OpenCV DNN, ONNX).
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>

#include "core/generative/depth_checks.h"
#include "core/generative/depth_cv.h"
#include "core/generative/depth_grasp_planner.h"
#include "core/generative/map_grasps.h"
#include "core/generative/mat_map_view.h"
#include "core/generative/model_card.h"
#include "core/generative/plan_region.h"

namespace graspd {
namespace {

using generative_internal::ColourMat;
using generative_internal::DepthMat;
using generative_internal::InpaintDepthHoles;
using generative_internal::ResizeTo;
using generative_internal::ToRect;
using generative_internal::ViewOfFloatMat;

Error Precondition(const std::string& field, const std::string& message) {
  return Error{ErrorCode::kFailedPrecondition, field, message};
}

cv::Mat Blur(const cv::Mat& m, double sigma) {
  if (sigma <= 0) return m;
  cv::Mat out;
  cv::GaussianBlur(m, out, cv::Size(0, 0), sigma, sigma, cv::BORDER_REPLICATE);
  return out;
}

// The 1xCxHxW input blob of a crop, normalised as the card says.
cv::Mat MakeBlob(const GenerativeModelCard& card, const cv::Mat& depth_m, const cv::Mat& rgb) {
  const int h = depth_m.rows, w = depth_m.cols;
  const int shape[] = {1, static_cast<int>(card.channels.size()), h, w};
  cv::Mat blob(4, shape, CV_32F);
  cv::Mat depth_n = depth_m - cv::mean(depth_m)[0];
  cv::min(cv::max(depth_n, -card.depth_clip_m), card.depth_clip_m, depth_n);
  cv::Mat rgb_n;
  if (!rgb.empty()) {
    rgb.convertTo(rgb_n, CV_32FC3, 1.0 / card.colour_scale);
    const cv::Scalar m = cv::mean(rgb_n);
    rgb_n -= cv::Scalar::all((m[0] + m[1] + m[2]) / 3.0);
  }
  std::vector<cv::Mat> rgb_planes;
  if (!rgb_n.empty()) cv::split(rgb_n, rgb_planes);
  for (std::size_t c = 0; c < card.channels.size(); ++c) {
    cv::Mat plane(h, w, CV_32F, blob.ptr<float>(0, static_cast<int>(c)));
    switch (card.channels[c]) {
      case InputChannel::kDepth:
        depth_n.copyTo(plane);
        break;
      case InputChannel::kRed:
        rgb_planes[0].copyTo(plane);
        break;
      case InputChannel::kGreen:
        rgb_planes[1].copyTo(plane);
        break;
      case InputChannel::kBlue:
        rgb_planes[2].copyTo(plane);
        break;
    }
  }
  return blob;
}

class GenerativePlanner final : public DepthGraspPlanner {
 public:
  GenerativePlanner(GenerativeModelCard card, std::vector<uchar> model, int threads)
      : card_(std::move(card)),
        model_(std::move(model)),
        threads_(threads),
        name_("generative:" + card_.name) {}

  const std::string& name() const override { return name_; }

  // Runs the network on a blob; FAILED_PRECONDITION naming the card key that
  // disagrees with the model.
  Result<std::vector<cv::Mat>> Forward(const cv::Mat& blob) const {
    std::lock_guard<std::mutex> lock(mu_);
    const int previous_threads = cv::getNumThreads();
    cv::setNumThreads(threads_);
    struct Restore {
      int n;
      ~Restore() { cv::setNumThreads(n); }
    } restore{previous_threads};
    const std::pair<int, int> shape(blob.size[2], blob.size[3]);
    auto it = nets_.find(shape);
    try {
      if (it == nets_.end()) {
        // One net per input size: OpenCV re-plans a net (slowly) when the size changes.
        if (nets_.size() >= 4) nets_.clear();
        it = nets_.emplace(shape, cv::dnn::readNetFromONNX(model_)).first;
      }
    } catch (const cv::Exception& e) {
      return Precondition("generative.model_dir",
                          std::string("cannot load the model: ") + e.what());
    }
    cv::dnn::Net& net = it->second;
    try {
      net.setInput(blob, card_.input_name);
    } catch (const cv::Exception&) {
      return Precondition("generative.card_path",
                          "input.name: '" + card_.input_name + "' is not an input of the model");
    }
    const std::vector<std::string> available = net.getUnconnectedOutLayersNames();
    const std::pair<const char*, const std::string*> outputs[] = {
        {"outputs.quality", &card_.quality_output},
        {"outputs.cos2theta", &card_.cos_output},
        {"outputs.sin2theta", &card_.sin_output},
        {"outputs.width", &card_.width_output}};
    std::vector<std::string> names;
    for (const auto& [key, name] : outputs) {
      if (std::find(available.begin(), available.end(), *name) == available.end()) {
        std::string list;
        for (const std::string& a : available) list += (list.empty() ? "" : ", ") + a;
        return Precondition("generative.card_path", std::string(key) + ": '" + *name +
                                                        "' is not an output of the model (it has " +
                                                        list + ")");
      }
      names.push_back(*name);
    }
    std::vector<cv::Mat> out;
    try {
      net.forward(out, names);
    } catch (const cv::Exception& e) {
      std::ostringstream s;
      s << "input: the model rejects a 1x" << blob.size[1] << "x" << blob.size[2] << "x"
        << blob.size[3] << " input (input.channels / input.width / input.height): " << e.what();
      nets_.erase(shape);
      return Precondition("generative.card_path", s.str());
    }
    for (std::size_t i = 0; i < out.size(); ++i) {
      // The net reuses its output buffers on the next forward pass.
      out[i] = out[i].clone();
      const cv::Mat& o = out[i];
      if (o.dims != 4 || o.size[0] != 1 || o.size[1] != 1 || o.size[2] != blob.size[2] ||
          o.size[3] != blob.size[3] || o.type() != CV_32F) {
        return Precondition(
            "generative.card_path",
            std::string(outputs[i].first) + ": output is not 1x1xHxW float32 of the input's size");
      }
    }
    return out;
  }

  Result<DepthPlanResult> Plan(const DepthPlanRequest& request,
                               const StopToken& stop) const override {
    try {
      return PlanUnchecked(request, stop);
    } catch (const cv::Exception& e) {
      return Error{ErrorCode::kInternal, "", std::string("OpenCV: ") + e.what()};
    }
  }

 private:
  Result<DepthPlanResult> PlanUnchecked(const DepthPlanRequest& request,
                                        const StopToken& stop) const {
    if (MaybeError e = ValidateDepthPlanRequest(request, card_.NeedsColour())) return *e;
    DepthPlanResult result;
    StageClock clock(result.timings);
    const PlanRegion region =
        ChoosePlanRegion(request, RegionPolicy{card_.input_width_px, card_.input_height_px,
                                               card_.any_input_size, card_.size_multiple});
    const cv::Size map_size(region.map_width, region.map_height);
    const cv::Rect crop = ToRect(region.crop);
    const cv::Mat depth = ResizeTo(InpaintDepthHoles(DepthMat(*request.depth)(crop)), map_size);
    cv::Mat rgb;
    if (card_.NeedsColour()) rgb = ResizeTo(ColourMat(*request.color)(crop), map_size);
    const cv::Mat blob = MakeBlob(card_, depth, rgb);
    clock.Lap("preprocess");
    if (MaybeError e = stop.Check("forward")) return *e;

    clock.Restart();
    Result<std::vector<cv::Mat>> out = Forward(blob);
    if (!out.ok()) return out.error();
    clock.Lap("forward");
    if (MaybeError e = stop.Check("peaks")) return *e;

    clock.Restart();
    auto plane = [&](int i) { return cv::Mat(map_size, CV_32F, (*out)[i].ptr<float>()); };
    cv::Mat angle(map_size, CV_32F);
    const cv::Mat cos2 = plane(1), sin2 = plane(2);
    const float sign = card_.angle_convention == AngleConvention::kImageYUp ? -1.0f : 1.0f;
    for (int v = 0; v < map_size.height; ++v) {
      for (int u = 0; u < map_size.width; ++u) {
        angle.at<float>(v, u) =
            sign * 0.5f * std::atan2(sin2.at<float>(v, u), cos2.at<float>(v, u));
      }
    }
    const cv::Mat quality = Blur(plane(0), card_.quality_sigma_px);
    angle = Blur(angle, card_.angle_sigma_px);
    const cv::Mat width = Blur(plane(3) * card_.width_scale_px, card_.width_sigma_px);
    MapGraspOptions options;
    options.peaks.min_distance_px = card_.peak_min_distance_px;
    options.peaks.threshold = static_cast<float>(card_.peak_threshold);
    options.jaw_length_ratio = card_.jaw_length_ratio;
    result.grasps_C = GraspsFromMaps(
        GraspMapsView{ViewOfFloatMat(quality), ViewOfFloatMat(angle), ViewOfFloatMat(width)},
        region, request, options, name_, &result.reason);
    clock.Lap("peaks");
    return result;
  }

  GenerativeModelCard card_;
  std::vector<uchar> model_;
  int threads_;
  std::string name_;
  mutable std::mutex mu_;
  mutable std::map<std::pair<int, int>, cv::dnn::Net> nets_;
};

}  // namespace

MaybeError ValidateGenerativeModelSpec(const GenerativeModelSpec& spec) {
  if (spec.threads < 1) return InvalidArgument("generative.threads", "must be >= 1");
  return std::nullopt;
}

Result<std::unique_ptr<DepthGraspPlanner>> LoadGenerativePlanner(const GenerativeModelSpec& spec) {
  namespace fs = std::filesystem;
  if (auto e = ValidateGenerativeModelSpec(spec)) return *e;
  const std::string card_path = spec.card_path.empty()
                                    ? (fs::path(spec.model_dir) / "model_card.yaml").string()
                                    : spec.card_path;
  Result<GenerativeModelCard> card = LoadModelCard(card_path);
  if (!card.ok()) return card.error();
  const std::string model_path = (fs::path(spec.model_dir) / card->model_file).string();
  std::ifstream file(model_path, std::ios::binary);
  if (!file) return Precondition("generative.model_dir", "cannot read '" + model_path + "'");
  std::vector<uchar> bytes((std::istreambuf_iterator<char>(file)),
                           std::istreambuf_iterator<char>());
  try {
    (void)cv::dnn::readNetFromONNX(bytes);
  } catch (const cv::Exception& e) {
    return Precondition("generative.model_dir",
                        "'" + model_path + "' is not a loadable ONNX model: " + e.what());
  }
  auto planner = std::make_unique<GenerativePlanner>(*card, std::move(bytes), spec.threads);
  // A dry run at the card's input size checks the card against the model.
  const int shape[] = {1, static_cast<int>(card->channels.size()), card->input_height_px,
                       card->input_width_px};
  const cv::Mat zeros(4, shape, CV_32F, cv::Scalar(0));
  Result<std::vector<cv::Mat>> dry = planner->Forward(zeros);
  if (!dry.ok()) return dry.error();
  return std::unique_ptr<DepthGraspPlanner>(std::move(planner));
}

}  // namespace graspd

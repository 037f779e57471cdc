// Accumulation. Per-point frame stamps make "a grasp / contact point this
// frame" distinct per frame without clearing arrays: a point near several
// fingertips (or several parts) is counted once, with its largest weight.
#include "core/pipelines/demonstration/demonstration_analyzer.h"

#include <algorithm>
#include <cmath>

#include "core/demonstration/contact_map.h"
#include "core/demonstration/part_contact.h"
#include "core/mesh/point_kd_tree.h"
#include "core/pipelines/demonstration/demonstration_validation.h"

namespace graspd {

struct PartState {
  PartState(DemonstrationPart p, std::size_t fingers)
      : part(std::move(p)),
        tree(part.p_PM),
        grasp(part.p_PM.size(), 0.0f),
        contact(part.p_PM.size(), 0.0f),
        touched(fingers, std::vector<std::uint8_t>(part.p_PM.size(), 0)),
        touched_count(fingers, 0),
        grasp_stamp(part.p_PM.size(), 0),
        grasp_weight(part.p_PM.size(), 0.0f),
        contact_stamp(part.p_PM.size(), 0),
        near(part.p_PM.size(), 0) {}

  DemonstrationPart part;
  PointKdTree tree;
  std::vector<float> grasp, contact;
  std::vector<TimedPose> trajectory;
  std::vector<std::vector<std::uint8_t>> touched;  // [finger][point]: ever within r_g
  std::vector<std::uint32_t> touched_count;        // [finger]
  std::vector<std::uint64_t> grasp_stamp;          // frame that last hit the point
  std::vector<float> grasp_weight;                 // its largest weight in that frame
  std::vector<std::uint32_t> grasp_hits;           // points hit this frame
  std::vector<std::uint64_t> contact_stamp;
  std::vector<std::uint8_t> near;  // scratch for FindContacts
};

struct DemonstrationAnalyzer::State {
  std::vector<PartState> parts;
  std::vector<std::string> finger_names;
  DemonstrationConfig config;
  std::vector<FingertipSample> fingertips;
  std::optional<double> last_t_s;
  std::uint64_t frames = 0;
};

graspd::Result<DemonstrationAnalyzer> DemonstrationAnalyzer::Create(
    std::vector<DemonstrationPart> parts, std::vector<std::string> finger_names,
    DemonstrationConfig config) {
  if (MaybeError e = demonstration_internal::ValidateSetup(parts, finger_names, config)) return *e;
  auto state = std::make_unique<State>();
  state->parts.reserve(parts.size());
  for (DemonstrationPart& p : parts) state->parts.emplace_back(std::move(p), finger_names.size());
  state->finger_names = std::move(finger_names);
  state->config = config;
  return DemonstrationAnalyzer(std::move(state));
}

DemonstrationAnalyzer::DemonstrationAnalyzer(std::unique_ptr<State> state)
    : state_(std::move(state)) {}
DemonstrationAnalyzer::DemonstrationAnalyzer(DemonstrationAnalyzer&&) noexcept = default;
DemonstrationAnalyzer& DemonstrationAnalyzer::operator=(DemonstrationAnalyzer&&) noexcept = default;
DemonstrationAnalyzer::~DemonstrationAnalyzer() = default;

const std::vector<std::string>& DemonstrationAnalyzer::finger_names() const {
  return state_->finger_names;
}
std::size_t DemonstrationAnalyzer::num_parts() const { return state_->parts.size(); }

namespace {

void AddGrasp(PartState& s, const Pose& X_CP, const std::vector<Eigen::Vector3d>& p_CF,
              const DemonstrationConfig& config, std::uint64_t stamp, PartFrameReport& report) {
  const Pose X_PC = X_CP.inverse();
  const auto r_g = static_cast<float>(config.grasp_radius_m);
  s.grasp_hits.clear();
  for (std::size_t f = 0; f < p_CF.size(); ++f) {
    const Eigen::Vector3f p_PF = (X_PC * p_CF[f]).cast<float>();
    std::uint32_t hits = 0;
    s.tree.ForEachInRadius(p_PF, r_g, [&](std::uint32_t i, float d2) {
      ++hits;
      const float w = config.weight_by_distance ? std::max(0.0f, 1.0f - std::sqrt(d2) / r_g) : 1.0f;
      if (s.grasp_stamp[i] != stamp) {
        s.grasp_stamp[i] = stamp;
        s.grasp_weight[i] = w;
        s.grasp_hits.push_back(i);
      } else {
        s.grasp_weight[i] = std::max(s.grasp_weight[i], w);
      }
      if (!s.touched[f][i]) {
        s.touched[f][i] = 1;
        ++s.touched_count[f];
      }
    });
    report.grasp_points_per_finger[f] = hits;
  }
  for (std::uint32_t i : s.grasp_hits) s.grasp[i] += s.grasp_weight[i];
  report.grasp_points = static_cast<std::uint32_t>(s.grasp_hits.size());
}

// Moves FindContacts' marks into the part's per-frame stamp, counting new ones.
void CollectContacts(PartState& s, std::uint64_t stamp, PartFrameReport& report) {
  for (std::size_t i = 0; i < s.near.size(); ++i) {
    if (!s.near[i]) continue;
    s.near[i] = 0;
    if (s.contact_stamp[i] == stamp) continue;
    s.contact_stamp[i] = stamp;
    s.contact[i] += 1.0f;
    ++report.contact_points;
  }
}

}  // namespace

graspd::Result<FrameReport> DemonstrationAnalyzer::AddFrame(
    double t_s, const std::vector<std::optional<Pose>>& X_CP,
    const std::optional<std::vector<Eigen::Vector3d>>& p_CF) {
  State& st = *state_;
  if (MaybeError e = demonstration_internal::ValidateFrame(t_s, st.last_t_s, st.parts.size(),
                                                           st.finger_names.size(), X_CP, p_CF)) {
    return *e;
  }
  st.last_t_s = t_s;
  const std::uint64_t stamp = ++st.frames;
  FrameReport report;
  report.t_s = t_s;
  report.parts.resize(st.parts.size());
  for (std::size_t i = 0; i < st.parts.size(); ++i) {
    PartFrameReport& r = report.parts[i];
    r.grasp_points_per_finger.assign(st.finger_names.size(), 0);
    r.seen = X_CP[i].has_value();
    if (!r.seen) continue;
    st.parts[i].trajectory.push_back({t_s, *X_CP[i]});
    if (p_CF) AddGrasp(st.parts[i], *X_CP[i], *p_CF, st.config, stamp, r);
  }
  const auto r_c = static_cast<float>(st.config.contact_radius_m);
  for (std::size_t a = 0; a < st.parts.size(); ++a) {
    if (!X_CP[a]) continue;
    for (std::size_t b = a + 1; b < st.parts.size(); ++b) {
      if (!X_CP[b]) continue;
      const Pose X_AB = X_CP[a]->inverse() * *X_CP[b];
      FindContacts(st.parts[a].tree, st.parts[b].tree, X_AB, r_c, st.parts[a].near,
                   st.parts[b].near);
      CollectContacts(st.parts[a], stamp, report.parts[a]);
      CollectContacts(st.parts[b], stamp, report.parts[b]);
    }
  }
  if (p_CF) st.fingertips.push_back({t_s, *p_CF});
  return report;
}

DemonstrationResult DemonstrationAnalyzer::Result() const {
  const State& st = *state_;
  DemonstrationResult out;
  out.frames = st.frames;
  out.fingertips = st.fingertips;
  for (const PartState& s : st.parts) {
    PartDemonstrationResult& p = out.parts.emplace_back();
    p.name = s.part.name;
    p.grasp_count = s.grasp;
    p.contact_count = s.contact;
    p.grasp_equalized = EqualizeCounts(s.grasp);
    p.contact_equalized = EqualizeCounts(s.contact);
    p.trajectory = s.trajectory;
    const double area_per_point = s.part.surface_area_m2 / static_cast<double>(s.part.p_PM.size());
    for (std::size_t f = 0; f < st.finger_names.size(); ++f) {
      p.fingers.push_back(
          {st.finger_names[f], s.touched_count[f], s.touched_count[f] * area_per_point});
    }
  }
  return out;
}

}  // namespace graspd

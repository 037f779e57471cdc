#include "client/graspctl/demo_requests.h"

#include <algorithm>
#include <utility>

#include "client/graspctl/demo_setup.h"

namespace graspd::graspctl {
namespace {

// Puts the glove's columns in the set-up's finger order (or names the set-up's fingers).
MaybeError MatchFingers(GloveSamples& glove, v1::DemonstrationSetup& setup) {
  v1::DemonstrationGlove* spec = setup.mutable_glove();
  if (spec->finger_names().empty()) {
    for (const std::string& f : glove.fingers) spec->add_finger_names(f);
    return std::nullopt;
  }
  std::vector<std::size_t> column;
  for (const std::string& name : spec->finger_names()) {
    auto it = std::find(glove.fingers.begin(), glove.fingers.end(), name);
    if (it == glove.fingers.end()) {
      return InvalidArgument("glove.fingers", "finger '" + name + "' is not in the glove input");
    }
    column.push_back(static_cast<std::size_t>(it - glove.fingers.begin()));
  }
  for (std::vector<Eigen::Vector3d>& tips : glove.p_GF) {
    std::vector<Eigen::Vector3d> ordered;
    for (std::size_t c : column) ordered.push_back(tips[c]);
    tips = std::move(ordered);
  }
  glove.fingers.assign(spec->finger_names().begin(), spec->finger_names().end());
  return std::nullopt;
}

}  // namespace

bool SplitAssignment(const std::string& text, std::string* name, std::string* value) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size()) return false;
  *name = text.substr(0, eq);
  *value = text.substr(eq + 1);
  return true;
}

v1::AnalyzeDemonstrationRequest GloveRequest(const GloveSamples& glove, std::size_t i) {
  v1::AnalyzeDemonstrationRequest request;
  request.mutable_glove_sample()->set_timestamp_s(glove.t_s[i]);
  for (const Eigen::Vector3d& p : glove.p_GF[i]) {
    v1::Vector3* v = request.mutable_glove_sample()->add_fingertips_m();
    v->set_x(p.x());
    v->set_y(p.y());
    v->set_z(p.z());
  }
  return request;
}

v1::AnalyzeDemonstrationRequest PosesRequest(const std::vector<ObjectMotion>& motions,
                                             std::size_t k) {
  v1::AnalyzeDemonstrationRequest request;
  v1::ObjectPoses* poses = request.mutable_object_poses();
  poses->set_timestamp_s(motions[0].t_s[k]);
  for (const ObjectMotion& motion : motions) {
    if (k >= motion.X_WP.size()) continue;
    v1::PartPose* part = poses->add_part_poses();
    part->set_part_name(motion.name);
    const Pose& X = motion.X_WP[k];
    const Eigen::Quaterniond q(X.rotation());
    part->mutable_pose()->mutable_position()->set_x(X.translation().x());
    part->mutable_pose()->mutable_position()->set_y(X.translation().y());
    part->mutable_pose()->mutable_position()->set_z(X.translation().z());
    part->mutable_pose()->mutable_orientation()->set_x(q.x());
    part->mutable_pose()->mutable_orientation()->set_y(q.y());
    part->mutable_pose()->mutable_orientation()->set_z(q.z());
    part->mutable_pose()->mutable_orientation()->set_w(q.w());
  }
  return request;
}

v1::AnalyzeDemonstrationRequest FrameRequest(EncodedFrame frame) {
  v1::AnalyzeDemonstrationRequest request;
  request.mutable_frame()->set_timestamp_s(frame.t_s);
  request.mutable_frame()->mutable_image()->set_encoding(frame.png ? v1::IMAGE_ENCODING_PNG
                                                                   : v1::IMAGE_ENCODING_JPEG);
  request.mutable_frame()->mutable_image()->set_data(std::move(frame.bytes));
  return request;
}

Result<DemoStreamInputs> LoadDemoStreamInputs(const DemoArgs& demo) {
  std::vector<std::pair<std::string, std::string>> meshes;
  for (const std::string& m : demo.object_meshes) {
    std::string name, file;
    SplitAssignment(m, &name, &file);
    meshes.emplace_back(name, file);
  }
  DemoStreamInputs in;
  Result<v1::DemonstrationSetup> setup = LoadDemoSetup(demo.setup_path, meshes);
  if (!setup.ok()) return setup.error();
  in.setup = std::move(setup).value();
  const bool mocap = !demo.object_motions.empty();
  in.setup.set_pose_source(mocap ? v1::POSE_SOURCE_MOCAP : v1::POSE_SOURCE_MARKERS);
  const double unit = demo.mocap_metres_per_unit;
  if (!demo.glove_csv.empty()) {
    Result<GloveSamples> glove = ReadGloveCsv(demo.glove_csv);
    if (!glove.ok()) return glove.error();
    in.glove = std::move(glove).value();
  } else if (!demo.glove_bvh.empty()) {
    Result<GloveSamples> glove = ReadGloveBvh(demo.glove_bvh, unit, demo.stride, !mocap);
    if (!glove.ok()) return glove.error();
    in.glove = std::move(glove).value();
  }
  if (in.glove) {
    if (MaybeError e = MatchFingers(*in.glove, in.setup)) return *e;
  }
  if (mocap) {
    for (const std::string& m : demo.object_motions) {
      std::string name, file;
      SplitAssignment(m, &name, &file);
      Result<ObjectMotion> motion = ReadObjectMotion(name, file, unit, demo.stride);
      if (!motion.ok()) return motion.error();
      in.motions.push_back(std::move(motion).value());
    }
  } else {
    Result<FrameSource> frames = FrameSource::Open(demo.frames_dir, demo.fps);
    if (!frames.ok()) return frames.error();
    in.frames.emplace(std::move(frames).value());
  }
  return in;
}

}  // namespace graspd::graspctl

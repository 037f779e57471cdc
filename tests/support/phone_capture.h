#pragma once
// The instant-ngp fox capture (shared data phone/instant_ngp_fox) loaded with
// graspd's own reader, for pipeline D's tests and benchmarks.

#include <cstddef>
#include <filesystem>
#include <vector>

#include "core/capture/sfm/capture_types.h"
#include "core/common/result.h"

namespace graspd::testing {

// Metres per NeRF unit of the fox capture (its poses are in arbitrary units:
// instant-ngp's colmap2nerf rescales COLMAP's poses so that the cameras sit a
// few units from the origin).
//
// How it was chosen: the subject is a taxidermy red-fox head mounted on a
// wooden plaque on a papered wall. The cameras' optical axes meet (least
// squares) at one point, 3.8-6.3 units (median 5.05) from the cameras. In
// 0001.jpg the mount, ear tips to the plaque's bottom, spans about 1220 of
// 1920 rows with fy = 1374 px, i.e. 0.89 x the viewing distance = about 4.5
// units; such a mount stands about 0.40 m, so 0.40 / 4.5 = 0.089 m per unit.
// Checked on the sparse cloud at 0.09: the wall (RANSAC plane, 8.2k of 19.4k
// points) is 0.47 m from the first camera (an arm's-length phone capture),
// the head stands 0.22 m off the wall (95th percentile of the off-wall
// points), and in 0030.jpg the head, ear tip to chin, spans 700 px at about
// 0.33 m: 0.17 m, as a red fox's (ears 8-10 cm above a 9-10 cm tall head).
// All three agree within about 15 %, so the value is good to roughly ±15 %.
inline constexpr double kFoxMetersPerUnit = 0.09;

// The fox folder (DataPath("phone/instant_ngp_fox")).
std::filesystem::path FoxCaptureDir();

struct PhoneCapture {
  CaptureCameraModel camera;
  std::vector<CaptureFrame> frames;  // poses in metres (kFoxMetersPerUnit), OpenCV axes
  std::size_t skipped = 0;           // listed but missing images
};

// Reads transforms.json with ReadTransformsJson and decodes up to max_frames
// frames (0 = all) with LoadCaptureFrames.
Result<PhoneCapture> LoadFoxCapture(std::size_t max_frames = 0);

}  // namespace graspd::testing

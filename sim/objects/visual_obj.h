#pragma once
// The visual mesh of an object folder for the renderer: an OBJ with texture coordinates
// ("v", "vt", "f v/vt[/vn]") and its material (the .mtl's Kd as the flat colour, map_Kd as the
// texture when that image exists). Geometry comes from core/mesh's reader (which checks every
// index); this adds the per-corner uv the renderer samples. Errors name the file and line.

#include <string>

#include "core/common/result.h"
#include "sim/render/depth_renderer.h"

namespace graspd::sim {

// `obj_path`'s mesh with colour: texture (PNG/JPEG via OpenCV) when the material names one that
// exists, else the material's Kd, else `fallback_rgb`.
Result<RenderMesh> LoadVisualObj(const std::string& obj_path, const Eigen::Vector3f& fallback_rgb);

}  // namespace graspd::sim

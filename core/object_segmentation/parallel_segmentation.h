#pragma once
// Segments every labelled cloud of a frame with its class's method, in
// parallel on `threads` workers (objects are independent). Thread-safe.

#include <vector>

#include "core/common/result.h"
#include "core/detection/labelled_cloud.h"
#include "core/object_segmentation/class_method_table.h"
#include "core/object_segmentation/object_segmenter.h"

namespace graspd {

// One entry per input, in input order; an object's error does not stop the
// others (its Error's field is "objects[<index>]", or the config's key). The
// method is table.MethodFor(detection.label). `threads` <= 1 runs serially on
// the caller's thread; otherwise a tbb::task_arena of `threads` workers, one
// object per task. Results do not depend on `threads` (seeded RANSAC).
std::vector<Result<ObjectSegment>> SegmentObjects(const std::vector<LabelledCloud>& objects,
                                                  const ClassMethodTable& table,
                                                  const SegmentationContext& context,
                                                  const SegmentationConfig& config, int threads);

}  // namespace graspd

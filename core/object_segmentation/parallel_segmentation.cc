#include "core/object_segmentation/parallel_segmentation.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <optional>
#include <string>

namespace graspd {

std::vector<Result<ObjectSegment>> SegmentObjects(const std::vector<LabelledCloud>& objects,
                                                  const ClassMethodTable& table,
                                                  const SegmentationContext& context,
                                                  const SegmentationConfig& config, int threads) {
  // Result has no empty state; each slot is written by exactly one task.
  std::vector<std::optional<Result<ObjectSegment>>> slots(objects.size());
  const auto segment_one = [&](std::size_t i) {
    const LabelledCloud& object = objects[i];
    slots[i].emplace(SegmentObject(object.cloud, table.MethodFor(object.detection.label), context,
                                   config, "objects[" + std::to_string(i) + "]"));
  };
  if (threads <= 1 || objects.size() <= 1) {
    for (std::size_t i = 0; i < objects.size(); ++i) segment_one(i);
  } else {
    // A private arena bounds the workers to `threads` whatever else uses TBB;
    // grain 1: objects differ a lot in size, so let idle workers steal.
    tbb::task_arena arena(threads);
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, objects.size(), 1),
                        [&](const tbb::blocked_range<std::size_t>& range) {
                          for (std::size_t i = range.begin(); i != range.end(); ++i) segment_one(i);
                        });
    });
  }
  std::vector<Result<ObjectSegment>> out;
  out.reserve(objects.size());
  for (auto& slot : slots) out.push_back(std::move(*slot));
  return out;
}

}  // namespace graspd

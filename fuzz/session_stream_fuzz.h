#pragma once
// The shape of graspd's set-up-then-frames streams (TrackGrasp,
// BuildObjectModel) as a fuzz target: the input is varint-delimited request
// messages (fuzz/delimited_messages.h); the first must carry the set-up and
// creates the session, every later one carries a frame for it. Invariant: a
// refusal names its field. Sessions take the server's default configuration
// and models (the analytic depth planner; no detector, so class targets are
// refused as the server refuses them).

#include <cstdint>
#include <memory>
#include <string_view>

#include "core/common/check.h"
#include "fuzz/delimited_messages.h"
#include "server/config/server_config.h"
#include "server/models/pipeline_models.h"

namespace graspd::fuzz {

// Request: the stream's request message (has_setup() / setup()). create(setup, config, models)
// → Result<Session>; add(session, request) → a Result for every later message.
template <typename Request, typename Create, typename Add>
int FuzzSessionStream(const std::uint8_t* data, std::size_t size, Create create, Add add) {
  static const server::ServerConfig config;
  static const std::shared_ptr<const server::PipelineModels> models = [] {
    Result<std::shared_ptr<const server::PipelineModels>> loaded =
        server::PipelineModels::Load(config);
    GRASPD_CHECK(loaded.ok());
    return *loaded;
  }();
  std::string_view in(reinterpret_cast<const char*>(data), size);
  std::string_view body;
  if (!NextDelimitedMessage(in, body)) return 0;
  Request first;
  if (!first.ParseFromArray(body.data(), static_cast<int>(body.size())) || !first.has_setup()) {
    return 0;
  }
  auto session = create(first.setup(), config, models);
  if (!session.ok()) {
    GRASPD_CHECK(!session.error().field.empty());
    return 0;
  }
  for (int count = 0; count < 16 && NextDelimitedMessage(in, body); ++count) {
    Request request;
    if (!request.ParseFromArray(body.data(), static_cast<int>(body.size()))) return 0;
    if (request.has_setup()) return 0;  // the reactor ends such a stream
    auto answer = add(*session, request);
    if (!answer.ok()) GRASPD_CHECK(!answer.error().field.empty());
  }
  return 0;
}

}  // namespace graspd::fuzz

#pragma once
// A bidi stream whose first message is a set-up that creates a Session and
// whose other messages are items the session answers one by one
// (BuildObjectModel: views, TrackGrasp: frames). `Traits` supplies, as static
// members: kMethod (the full method name), IsSetup(request), Setup(request),
// Item(request), and the session's type. The session lives on the stream's
// strand (server/calls/strand_stream_reactor.h).

#include <cstdint>
#include <optional>

#include "server/calls/strand_stream_reactor.h"

namespace graspd::server {

template <typename Traits>
class SessionStreamReactor final
    : public StrandStreamReactor<typename Traits::Request, typename Traits::Response> {
  using Base = StrandStreamReactor<typename Traits::Request, typename Traits::Response>;

 public:
  SessionStreamReactor(ServiceContext& service, grpc::CallbackServerContext* context)
      : Base(service, context, Traits::kMethod) {}

 private:
  MaybeError Handle(typename Traits::Request& request) override {
    if (Traits::IsSetup(request)) {
      if (session_) return InvalidArgument("setup", "sent twice");
      auto session = Traits::Session::Create(Traits::Setup(request), this->service().config,
                                             this->service().models);
      if (!session.ok()) return session.error();
      session_.emplace(std::move(session).value());
      return std::nullopt;
    }
    if (!Traits::HasItem(request)) return InvalidArgument("part", "setup or an item is required");
    if (!session_) return SetupFirst();
    auto response = Traits::Add(*session_, request);
    if (!response.ok()) return response.error();
    this->Send(std::move(response).value());
    ++items_;
    return std::nullopt;
  }

  MaybeError End() override {
    if (!session_) return SetupFirst();
    this->log().Add({"items", static_cast<std::int64_t>(items_)});
    return std::nullopt;
  }

  static Error SetupFirst() {
    return Error{ErrorCode::kFailedPrecondition, "setup", "must be the first message"};
  }

  std::optional<typename Traits::Session> session_;  // strand-only
  std::uint64_t items_ = 0;
};

}  // namespace graspd::server

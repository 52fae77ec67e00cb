#pragma once
// A one-way network link model: each message sent at time t arrives at t + delay + jitter, or is
// lost with a probability. Delivery keeps the send order (a TCP-like stream, as the seeds'
// controllers use): an arrival is never earlier than the previous one. Deterministic for a seed.

#include <algorithm>
#include <deque>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/random.h"

namespace teletwin {

// link settings (scenario key `link`)
struct LinkConfig {
  double delay_s = 0;    // constant one-way delay
  double jitter_s = 0;   // extra delay, uniform in [0, jitter_s]
  double loss = 0;       // probability a message is lost, [0, 1)
  double timeout_s = 0;  // robot-side command watchdog (0 = off)
};

template <typename T>
class LinkChannel {
 public:
  LinkChannel(LinkConfig config, uint64_t seed, std::string_view stream)
      : config_(config), rng_(seed, stream) {
    if (config_.delay_s < 0 || config_.jitter_s < 0 || config_.loss < 0 || config_.loss >= 1)
      throw std::invalid_argument("LinkChannel: delay and jitter must be >= 0 and loss in [0, 1)");
  }

  // sends a message at time now_s; returns false if the link lost it
  bool Send(double now_s, T message) {
    ++sent_;
    // draw both numbers for every message so the stream does not depend on the outcome
    const double u_loss = rng_.Uniform();
    const double jitter = config_.jitter_s * rng_.Uniform();
    if (u_loss < config_.loss) {
      ++lost_;
      return false;
    }
    double arrive = now_s + config_.delay_s + jitter;
    if (!queue_.empty()) arrive = std::max(arrive, queue_.back().arrive_s);
    queue_.push_back({arrive, std::move(message)});
    return true;
  }

  // the oldest message that has arrived by now_s, removed from the link
  std::optional<T> Receive(double now_s) {
    if (queue_.empty() || queue_.front().arrive_s > now_s) return std::nullopt;
    T m = std::move(queue_.front().message);
    queue_.pop_front();
    return m;
  }

  // the newest message that has arrived by now_s (older arrivals are dropped), for state streams
  std::optional<T> ReceiveLatest(double now_s) {
    std::optional<T> out;
    while (auto m = Receive(now_s)) out = std::move(m);
    return out;
  }

  size_t Sent() const { return sent_; }
  size_t Lost() const { return lost_; }
  size_t InFlight() const { return queue_.size(); }
  const LinkConfig& Config() const { return config_; }

 private:
  struct Item {
    double arrive_s;
    T message;
  };
  LinkConfig config_;
  Rng rng_;
  std::deque<Item> queue_;
  size_t sent_ = 0, lost_ = 0;
};

}  // namespace teletwin

#pragma once
// A one-way network link model: each message sent at time t arrives at t + delay + jitter, or is
// lost with a probability. Delivery keeps the send order (a TCP-like stream, as the seeds'
// controllers use): an arrival is never earlier than the previous one. Deterministic for a seed.

#include <algorithm>
#include <vector>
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

// Messages are kept in a ring of slots that are copy-assigned, so a link carrying fixed-size
// messages (joint vectors of one robot) allocates nothing once its ring is large enough; the ring
// doubles when more messages are in flight than it holds. Every slot starts as a copy of
// `prototype`: one sized like the messages (joint vectors of the robot's size) means no slot
// allocates on its first use either.
template <typename T>
class LinkChannel {
 public:
  LinkChannel(LinkConfig config, uint64_t seed, std::string_view stream, size_t capacity = 64, const T& prototype = T{})
      : config_(config), rng_(seed, stream), prototype_{0.0, prototype},
        slots_(std::max<size_t>(capacity, 1), prototype_) {
    if (config_.delay_s < 0 || config_.jitter_s < 0 || config_.loss < 0 || config_.loss >= 1)
      throw std::invalid_argument("LinkChannel: delay and jitter must be >= 0 and loss in [0, 1)");
  }

  // sends a message at time now_s; returns false if the link lost it
  bool Send(double now_s, const T& message) {
    ++sent_;
    // draw both numbers for every message so the stream does not depend on the outcome
    const double u_loss = rng_.Uniform();
    const double jitter = config_.jitter_s * rng_.Uniform();
    if (u_loss < config_.loss) {
      ++lost_;
      return false;
    }
    double arrive = now_s + config_.delay_s + jitter;
    if (size_ > 0) arrive = std::max(arrive, slots_[(head_ + size_ - 1) % slots_.size()].arrive_s);
    if (size_ == slots_.size()) Grow();
    Item& slot = slots_[(head_ + size_) % slots_.size()];
    slot.arrive_s = arrive;
    slot.message = message;
    ++size_;
    return true;
  }

  // the oldest message that has arrived by now_s, copied into out and removed; false if none
  bool Receive(double now_s, T& out) {
    if (size_ == 0 || slots_[head_].arrive_s > now_s) return false;
    out = slots_[head_].message;
    head_ = (head_ + 1) % slots_.size();
    --size_;
    return true;
  }

  // the newest message that has arrived by now_s (older arrivals are dropped), for state streams
  bool ReceiveLatest(double now_s, T& out) {
    bool any = false;
    while (size_ > 0 && slots_[head_].arrive_s <= now_s) {
      head_ = (head_ + 1) % slots_.size();
      --size_;
      any = true;
    }
    if (any) out = slots_[(head_ + slots_.size() - 1) % slots_.size()].message;
    return any;
  }

  size_t Sent() const { return sent_; }
  size_t Lost() const { return lost_; }
  size_t InFlight() const { return size_; }
  const LinkConfig& Config() const { return config_; }

 private:
  struct Item {
    double arrive_s = 0;
    T message{};
  };
  void Grow() {
    std::vector<Item> bigger(slots_.size() * 2, prototype_);
    for (size_t i = 0; i < size_; ++i) bigger[i] = std::move(slots_[(head_ + i) % slots_.size()]);
    slots_ = std::move(bigger);
    head_ = 0;
  }
  LinkConfig config_;
  Rng rng_;
  Item prototype_;  // what a new slot starts as
  std::vector<Item> slots_;
  size_t head_ = 0, size_ = 0;
  size_t sent_ = 0, lost_ = 0;
};

}  // namespace teletwin

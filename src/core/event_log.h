#pragma once
// Events of a trial: refusals, clamps, safety stops, faults, phase changes. The running loop never
// throws; it records an event and returns a status. Events go into result.json in order.

#include <string>
#include <vector>

namespace teletwin {

// one timestamped event
struct Event {
  double time_s = 0;    // simulation time
  std::string kind;     // machine-readable kind, e.g. "command_refused", "safety_stop"
  std::string source;   // who raised it: plugin, port or device name
  std::string detail;   // human-readable detail naming the joint, field and value
};

// An append-only event list with a cap, so a fault repeated every tick cannot exhaust memory; the
// number of events dropped past the cap is counted per kind and reported.
class EventLog {
 public:
  explicit EventLog(size_t capacity = 10000) : capacity_(capacity) {}

  void Add(double time_s, std::string kind, std::string source, std::string detail) {
    ++total_;
    if (events_.size() >= capacity_) {
      ++dropped_;
      return;
    }
    events_.push_back({time_s, std::move(kind), std::move(source), std::move(detail)});
  }
  const std::vector<Event>& Events() const { return events_; }
  size_t Dropped() const { return dropped_; }
  size_t Total() const { return total_; }
  // number of recorded events of a kind
  size_t Count(const std::string& kind) const {
    size_t n = 0;
    for (const auto& e : events_) n += e.kind == kind;
    return n;
  }

 private:
  size_t capacity_;
  std::vector<Event> events_;
  size_t dropped_ = 0;
  size_t total_ = 0;
};

}  // namespace teletwin

#pragma once
// Controller events due at given times (docs/sequencing.md): an application's
// timeline, and the on_enter events of a TaskSequencer's states. fireDue()
// applies, in time order, every event due at t through the Controller's
// run-time API; a period without a due event does not allocate.
#include <functional>
#include <string>
#include <vector>

#include "hierarch/sequencing/controller_event.hpp"

namespace hierarch {

class EventTimeline {
 public:
  /// Called for each event applied (or, for a Custom one, to be applied by the
  /// caller): the time, the event, the description applyControllerEvent gave.
  using Listener = std::function<void(double t, const ControllerEvent& event, const std::string& description)>;

  /// Schedules `event` (not copied: it must outlive the timeline) at `time`,
  /// after the events already due at the same time.
  void schedule(double time, const ControllerEvent* event);
  /// Applies every event due at t (time <= t + 1e-9); returns how many.
  int fireDue(Controller& controller, double t, const Listener& listener);
  void clear() { pending_.clear(); }
  bool empty() const { return pending_.empty(); }
  /// Room for n pending events without allocating.
  void reserve(std::size_t n) { pending_.reserve(n); }

 private:
  struct Pending {
    double time;
    const ControllerEvent* event;
  };
  std::vector<Pending> pending_;
};

}  // namespace hierarch

#include "hierarch/sequencing/event_timeline.hpp"

#include <algorithm>

namespace hierarch {

void EventTimeline::schedule(double time, const ControllerEvent* event) {
  const Pending p{time, event};
  const auto at = std::upper_bound(pending_.begin(), pending_.end(), p,
                                   [](const Pending& a, const Pending& b) { return a.time < b.time; });
  pending_.insert(at, p);
}

int EventTimeline::fireDue(Controller& controller, double t, const Listener& listener) {
  int fired = 0;
  while (!pending_.empty() && pending_.front().time <= t + 1e-9) {
    const ControllerEvent& e = *pending_.front().event;
    pending_.erase(pending_.begin());
    const std::string text = applyControllerEvent(e, controller, t);
    if (listener) listener(t, e, text);
    ++fired;
  }
  return fired;
}

}  // namespace hierarch

#pragma once
// A scenario's `pushes:` section (docs/sandbox.md, "Pushes"): external
// forces on a robot link, each held constant over `duration` (force =
// impulse / duration, world axes, applied at the frame's origin), listed
// and/or drawn as a seeded random sequence of horizontal pushes, and how each
// push is judged (survived: no fall, no failed step, no foot slip beyond
// max_slip within `window` s after its start).
//
//   pushes:
//     frame: chest_link
//     duration: 0.1                      # s
//     list: [{at: 1.0, impulse: [3, 0, 0]}]   # N s
//     random: {start: 2, every: 2, impulse: [1, 6], seed: 1, order: random}
//             # size uniform in [min, max] N s, direction uniform; order
//             # `increasing`: the same draws, smallest first (a staircase)
//     judge: {window: 2.0, max_slip: 0.01, fall_height: 0.8}  # base below 0.8 x its initial height: a fall
#include <string>
#include <vector>

#include "hierarch/config/config_node.hpp"
#include "hierarch/model/model.hpp"

namespace hierarch::sandbox {

struct Push {
  double at = 0.0;
  Vector3 impulse = Vector3::Zero();  ///< N s, world
};

struct PushSequence {
  std::string frame;
  double duration = 0.1;
  std::vector<Push> pushes;  ///< sorted by time
  double window = 2.0, max_slip = 0.01, fall_height = 0.8;
  ConfigNode node;
  bool empty() const { return pushes.empty(); }
};

/// The most pushes a scenario may hold (a random sequence is bounded by it).
constexpr int kMaxPushes = 100000;

/// Reads the section (ConfigError at file:line); pushes after `end` are dropped.
PushSequence parsePushSequence(const ConfigNode& node, double end);

}  // namespace hierarch::sandbox

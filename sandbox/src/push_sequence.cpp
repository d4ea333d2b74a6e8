#include "hierarch/sandbox/push_sequence.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace hierarch::sandbox {
namespace {

double positiveKey(const ConfigNode& node, const char* key, double fallback) {
  const double v = node.get<double>(key, fallback);
  if (!(v > 0.0) || !std::isfinite(v)) node.failAt(key, "must be a positive number");
  return v;
}

void readList(const ConfigNode& node, double end, std::vector<Push>& out) {
  for (const ConfigNode& p : node.sequence("list", "push")) {
    if (!p.isMap()) p.fail("a push must be a map {at, impulse: [x, y, z]}");
    Push push;
    push.at = p.get<double>("at");
    if (!(push.at >= 0.0) || !std::isfinite(push.at)) p.failAt("at", "must be a time >= 0");
    push.impulse = p.vector("impulse", 3);
    if (!push.impulse.allFinite()) p.failAt("impulse", "expected 3 finite numbers (N s)");
    p.checkNoUnknownKeys();
    if (push.at <= end) out.push_back(push);
  }
}

void readRandom(const ConfigNode& node, double end, std::vector<Push>& out) {
  const ConfigNode r = node.child("random", "random");
  if (!r.valid()) return;
  if (!r.isMap()) node.failAt("random", "expected a map {start, every, impulse: [min, max], seed}");
  const double start = r.get<double>("start", 1.0);
  if (!(start >= 0.0) || !std::isfinite(start)) r.failAt("start", "must be a time >= 0");
  const double every = positiveKey(r, "every", 2.0);
  const VectorX size = r.vector("impulse", 2);
  if (!(size[0] >= 0.0 && size[1] >= size[0]) || !size.allFinite())
    r.failAt("impulse", "expected [min, max] with 0 <= min <= max (N s)");
  const int seed = r.boundedInt("seed", 1, 0, 1 << 30);
  const std::string order = r.get<std::string>("order", "random");
  if (order != "random" && order != "increasing")
    r.failAt("order", "expected 'random' (sizes in draw order) or 'increasing' (the same draws, smallest first)");
  r.checkNoUnknownKeys();
  if (start > end) return;
  const double count = std::floor((end - start) / every) + 1;
  if (count > kMaxPushes) r.failAt("every", "gives more than " + std::to_string(kMaxPushes) + " pushes");
  std::mt19937 rng(static_cast<unsigned>(seed));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double pi = std::acos(-1.0);
  std::vector<double> angles, sizes;
  for (int k = 0; k < static_cast<int>(count); ++k) {
    angles.push_back(2.0 * pi * unit(rng));
    sizes.push_back(size[0] + (size[1] - size[0]) * unit(rng));
  }
  if (order == "increasing") std::sort(sizes.begin(), sizes.end());
  for (int k = 0; k < static_cast<int>(count); ++k)
    out.push_back({start + k * every, sizes[k] * Vector3(std::cos(angles[k]), std::sin(angles[k]), 0.0)});
}

}  // namespace

PushSequence parsePushSequence(const ConfigNode& node, double end) {
  PushSequence s;
  s.node = node;
  if (!node.valid()) return s;
  if (!node.isMap()) node.fail("'pushes' must be a map {frame, duration, list, random, judge}");
  s.frame = node.get<std::string>("frame");
  s.duration = positiveKey(node, "duration", 0.1);
  readList(node, end, s.pushes);
  readRandom(node, end, s.pushes);
  if (static_cast<int>(s.pushes.size()) > kMaxPushes) node.fail("more than " + std::to_string(kMaxPushes) + " pushes");
  std::stable_sort(s.pushes.begin(), s.pushes.end(), [](const Push& a, const Push& b) { return a.at < b.at; });
  const ConfigNode judge = node.child("judge", "judge");
  if (judge.valid()) {
    if (!judge.isMap()) node.failAt("judge", "expected a map {window, max_slip, fall_height}");
    s.window = positiveKey(judge, "window", s.window);
    s.max_slip = positiveKey(judge, "max_slip", s.max_slip);
    s.fall_height = positiveKey(judge, "fall_height", s.fall_height);
    if (!(s.fall_height < 1.0)) judge.failAt("fall_height", "must be below 1 (a fraction of the base's initial height)");
    judge.checkNoUnknownKeys();
  }
  node.checkNoUnknownKeys();
  return s;
}

}  // namespace hierarch::sandbox

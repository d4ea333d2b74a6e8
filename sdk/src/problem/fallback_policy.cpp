#include "hierarch/problem/fallback_policy.hpp"

#include <cmath>
#include <string>

#include "hierarch/config/closest_name.hpp"

namespace hierarch {

FallbackPolicy FallbackPolicy::read(const ConfigNode& config) {
  FallbackPolicy policy;
  if (config.has("fallback_damping"))
    config.failAt("fallback_damping", "moved: write 'fallback: {type: damped-gravity, damping: " +
                                          config.child("fallback_damping").yaml().as<std::string>("D") +
                                          "}' (or type: relax, the default, which uses the damping when relaxing fails)");
  const ConfigNode node = config.child("fallback", "fallback");
  if (!node.valid()) return policy;
  if (!node.isMap()) config.failAt("fallback", "expected a map {type: relax | damped-gravity, damping: N m s/rad}");
  const std::string type = node.get<std::string>("type", "relax");
  if (type == "relax")
    policy.mode = Mode::Relax;
  else if (type == "damped-gravity")
    policy.mode = Mode::DampedGravity;
  else
    node.failAt("type", "unknown fallback '" + type + "'" + closestNameSuffix(type, {"relax", "damped-gravity"}) +
                            "; expected relax or damped-gravity");
  policy.damping = node.get<double>("damping", 0.0);
  if (!(policy.damping >= 0.0) || !std::isfinite(policy.damping))
    node.failAt("damping", "must be a finite number >= 0 (N m s/rad)");
  node.checkNoUnknownKeys();
  return policy;
}

}  // namespace hierarch

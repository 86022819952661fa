#include "sim/actor.hpp"

#include <utility>

namespace sim {
namespace {

constexpr std::pair<ActorKind, const char*> kKindNames[] = {{ActorKind::kParked, "parked"},
                                                            {ActorKind::kTraffic, "traffic"}};

}  // namespace

const char* to_string(ActorKind k) {
  for (const auto& [kind, name] : kKindNames) {
    if (kind == k) return name;
  }
  return "?";
}

std::optional<ActorKind> actor_kind_from_string(const std::string& s) {
  for (const auto& [kind, name] : kKindNames) {
    if (s == name) return kind;
  }
  return std::nullopt;
}

}  // namespace sim

#include "sim/loop/actor.hpp"

#include "sim/io/enum_names.hpp"

namespace sim {
namespace {

constexpr EnumName<ActorKind> kKindNames[] = {{ActorKind::kParked, "parked"},
                                              {ActorKind::kTraffic, "traffic"}};

}  // namespace

const char* to_string(ActorKind k) { return enum_name(kKindNames, k); }

std::optional<ActorKind> actor_kind_from_string(const std::string& s) {
  return enum_value(kKindNames, s);
}

}  // namespace sim

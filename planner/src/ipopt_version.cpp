#include <IpoptConfig.h>

#include "planner/planner.hpp"

namespace planner {

const char* ipopt_version() { return IPOPT_VERSION; }

}  // namespace planner

// Why a short spin: a step is some twenty parallel regions, each ending at a barrier. With libgomp's
// default (spin 300,000 times, then sleep) the thread that arrives first keeps its core busy, so when
// another process shares the other core the descheduled thread cannot move over, and every barrier waits
// out a time slice. droplet_free_R10 at 2 threads beside one busy process (particle-steps/s): default
// 7e4, GOMP_SPINCOUNT=1000 5.3e5, passive 5.5e5, 1 thread 5.7e5; on a quiet machine 1000 runs as fast as
// the default (1.00e6 both) and passive 4.5 % slower (docs/performance.md).
#include "omp_wait_policy.hpp"

#include <unistd.h>

#include <cstdlib>
#include <string>

namespace pfsph_app {

void useAShortBarrierSpinUnlessChosen(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT")) return;
  if (setenv("GOMP_SPINCOUNT", "1000", 0) != 0) return;
  execv("/proc/self/exe", argv);  // returns only on failure: then the run goes on with the default spin
}

const char* barrierWaitDescription() {
  static const std::string description = [] {
    if (const char* policy = std::getenv("OMP_WAIT_POLICY")) return std::string(policy);
    if (const char* spin = std::getenv("GOMP_SPINCOUNT")) return "spin" + std::string(spin);
    return std::string("default");
  }();
  return description.c_str();
}

}  // namespace pfsph_app

// Why passive: a step is some twenty parallel regions, each ending at a barrier. With libgomp's default
// policy the thread that arrives first spins there, so when another process shares a core the
// descheduled thread cannot move to the spinning one's core, and every barrier waits out a time slice:
// droplet_free_R10 at 2 threads next to one busy process ran at 7e4 particle-steps/s by default against
// 5.6e5 passive (5.7e5 at 1 thread). On a quiet machine passive costs the futex wake at each barrier
// (docs/performance.md has the measured cost).
#include "omp_wait_policy.hpp"

#include <unistd.h>

#include <cstdlib>

namespace pfsph_app {

void useThePassiveWaitPolicyUnlessChosen(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT")) return;
  if (setenv("OMP_WAIT_POLICY", "passive", 0) != 0) return;
  execv("/proc/self/exe", argv);  // returns only on failure: then the run goes on with the default policy
}

}  // namespace pfsph_app

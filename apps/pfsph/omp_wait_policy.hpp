#pragma once
//! OpenMP wait policy of the pfsph program (docs/performance.md, "Two threads on a loaded machine").

namespace pfsph_app {

//! Restarts the program with OMP_WAIT_POLICY=passive when the user chose neither OMP_WAIT_POLICY nor
//! GOMP_SPINCOUNT. The OpenMP runtime reads its wait policy once, when it is loaded, so the variable has
//! to be in the environment before the program starts; hence the restart. Returns (does nothing) when
//! a policy is already set or the restart fails.
void useThePassiveWaitPolicyUnlessChosen(char** argv);

}  // namespace pfsph_app

#pragma once
//! How long the pfsph program's OpenMP threads spin at a barrier (docs/performance.md, "Two threads on
//! a loaded machine").

namespace pfsph_app {

//! Restarts the program with GOMP_SPINCOUNT=1000 when the user set neither OMP_WAIT_POLICY nor
//! GOMP_SPINCOUNT. The OpenMP runtime reads both once, when it is loaded, so the variable has to be in
//! the environment before the program starts; hence the restart. Returns (does nothing) when either is
//! already set or the restart fails.
void useAShortBarrierSpinUnlessChosen(char** argv);

//! The wait policy this process runs with, for the bench line: OMP_WAIT_POLICY's value, "spin<N>" for
//! GOMP_SPINCOUNT=N, or "default".
const char* barrierWaitDescription();

}  // namespace pfsph_app

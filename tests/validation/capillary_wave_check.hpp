// The check of a standing capillary wave against Prosperetti's initial-value solution, shared by the
// validation and reduced tests. Reference (scripts/validation/capillary_wave.py, water at 20 °C,
// L = 1 mm, free surface): ω = 4244.1 rad/s and decay 73.54 1/s from the damped-cosine fit of a(t);
// the depth L/2 lowers ω by √tanh(kD) = 0.9981 (kD = π) and the decay by under 1 %.
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "capillary_wave.hpp"

namespace capillary_wave {

inline constexpr Real kReferenceOmega = 4244.1 * 0.99813;  //!< [rad/s]
inline constexpr Real kReferenceDecay = 73.54;             //!< [1/s]

//! Runs the wave at L/dx and checks ω within 5 % and the decay within 20 %; returns the relative
//! errors |Δω|/ω and |Δdecay|/decay (1 each when the surface froze).
inline std::pair<Real, Real> checkWave(Real wavelengthOverDx) {
  WaveOptions o;
  o.wavelengthOverDx = wavelengthOverDx;
  const WaveRun run = runCapillaryWave(o);
  const WaveFigures w = analyseWave(run.samples);
  std::cout << "capillary wave L/dx = " << wavelengthOverDx << ": " << w.zeroCrossings << " zero crossings, omega "
            << w.omega << " rad/s (reference " << kReferenceOmega << "), decay " << w.decay << " 1/s (reference "
            << kReferenceDecay << "), second half's mean a/a0 " << w.frozenAt << "\n";
  EXPECT_GE(w.zeroCrossings, 3) << "the surface froze at " << w.frozenAt << " of its start amplitude";
  if (w.zeroCrossings < 3) return {1, 1};
  EXPECT_NEAR(w.omega / kReferenceOmega, 1, 0.05);
  EXPECT_NEAR(w.decay / kReferenceDecay, 1, 0.20);
  return {std::abs(w.omega / kReferenceOmega - 1), std::abs(w.decay / kReferenceDecay - 1)};
}

}  // namespace capillary_wave

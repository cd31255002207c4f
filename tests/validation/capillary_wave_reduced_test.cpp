// The standing capillary wave of capillary_wave_test.cpp at its coarser resolution alone (12 s).
#include "capillary_wave_check.hpp"

TEST(CapillaryWaveReduced, FollowsProsperettiAtThirtyTwoParticlesPerWavelength) { capillary_wave::checkWave(32); }

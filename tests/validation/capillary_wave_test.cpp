// A standing capillary wave at the scene defaults against Prosperetti (1981) at two resolutions, the
// error falling with resolution (capillary_wave.hpp, capillary_wave_check.hpp).
#include "capillary_wave_check.hpp"

TEST(CapillaryWave, FollowsProsperettiAtTwoResolutions) {
  const auto coarse = capillary_wave::checkWave(32);
  const auto fine = capillary_wave::checkWave(64);
  EXPECT_LE(fine.first, coarse.first) << "the frequency error should fall with resolution";
  EXPECT_LE(fine.second, coarse.second) << "the decay error should fall with resolution";
}

#pragma once
// The in-plane law the RFT tests share: round numbers of the size of a
// granular medium's (not a calibration).
#include "contact/rft/rft_law.h"

namespace scincus::rft::test {

inline PlaneLaw sample_granular_law() {
  PlaneLaw l;
  l.C_S_N_m = 200.0;
  l.C_F_N_m = 40.0;
  l.C_L_N_m = 60.0;
  l.gamma = 2.5;
  return l;
}

}  // namespace scincus::rft::test

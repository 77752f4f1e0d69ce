// libFuzzer target: the DEM engine's checkpoint state (EngineBase::load_state).
#include "harness.h"

// SCINCUS_FUZZ_WRITE_SEEDS=DIR: write the seed inputs into DIR and exit.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (const char* d = std::getenv("SCINCUS_FUZZ_WRITE_SEEDS")) {
    scincus::fuzz::write_dem_state_seeds(d);
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 1 << 20) return -1;
  scincus::fuzz::dem_state_input(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}

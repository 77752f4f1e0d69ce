// The current SDK version, built with the pre-C++11 std::string layout: the
// version matches, the ABI does not, and the loader must say so before any
// std::string crosses. It registers nothing (it could not link to the
// kernel's std::string functions anyway).
#include <scincus/registry.h>

SCINCUS_PLUGIN_LIBRARY(wrong_abi) { (void)registry; }

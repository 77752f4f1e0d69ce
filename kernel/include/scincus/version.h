#pragma once
// The SDK version a plugin library is built against. Bump it whenever a
// public header changes layout or meaning; the loader refuses libraries built
// for another value.
#define SCINCUS_SDK_VERSION 7
#define SCINCUS_VERSION_STRING "0.1.0"

namespace scincus {
constexpr int kSdkVersion = SCINCUS_SDK_VERSION;
constexpr const char* kVersionString = SCINCUS_VERSION_STRING;
}  // namespace scincus

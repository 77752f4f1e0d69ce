#pragma once
// What the kernel library exports. libscincus is built with
// -fvisibility=hidden: only declarations marked SCINCUS_API (the SDK in
// these headers) are visible to plugins and programs; everything in
// kernel/src stays private, so a plugin cannot come to depend on it.
#define SCINCUS_API __attribute__((visibility("default")))

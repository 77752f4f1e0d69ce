#include <scincus/registry.h>

static void register_nothing(scincus::Registry&) {}

extern "C" __attribute__((visibility("default"))) const scincus::PluginLibraryEntry* scincus_plugin_entry() {
  static const scincus::PluginLibraryEntry entry{SCINCUS_SDK_VERSION + 41, SCINCUS_PLUGIN_ABI, "wrong_sdk",
                                                    &register_nothing};
  return &entry;
}

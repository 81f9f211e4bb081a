// A law plugin that says it was built for another vfsim version: the host
// must refuse it from its mark, before any of its code runs. Its static
// constructor would say so if it ran.
#undef VFSIM_PLUGIN_BUILT_FOR
#define VFSIM_PLUGIN_BUILT_FOR "0.0.0-other"
#include "tools/scenario/law_plugin.h"

#include <cstdio>

namespace {
struct Announce {
  Announce() { std::fputs("other_version plugin: my code ran\n", stderr); }
} announce;
}  // namespace

VFSIM_LAW_PLUGIN {}

// A law plugin built for another vfsim version that carries, ahead of its
// real mark, a decoy: this vfsim's mark as ordinary data. The host reads the
// mark from its section only, so it refuses the library as built for
// 0.0.0-decoy before any of its code runs. With DECOY_TWO_MARKS the decoy
// sits in the mark's section too: a library with two marks, refused as such.
#include <cstdio>

#define VFSIM_DECOY_TEXT "vfsim law plugin, built for vfsim " VFSIM_PLUGIN_BUILT_FOR
#ifdef DECOY_TWO_MARKS
__attribute__((used, retain, section(".vfsim_plugin_mark"))) static const char decoy[] = VFSIM_DECOY_TEXT;
#else
__attribute__((used)) static const char decoy[] = VFSIM_DECOY_TEXT;
#endif

#ifndef DECOY_TWO_MARKS
#undef VFSIM_PLUGIN_BUILT_FOR
#define VFSIM_PLUGIN_BUILT_FOR "0.0.0-decoy"
#endif
#include "tools/scenario/law_plugin.h"

namespace {
struct Announce {
  Announce() { std::fputs("decoy plugin: my code ran\n", stderr); }
} announce;
}  // namespace

VFSIM_LAW_PLUGIN {}

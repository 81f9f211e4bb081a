// Writing a control law as a plugin: a shared library that `vfsim` (run,
// sweep, render, calibrate, schema), the Python package and the cluster
// scripts load, so `control.law: my_law` and its `control.my_law:` block
// work in every command (examples/custom_law/).
//
//   #include "tools/scenario/law_plugin.h"
//   VFSIM_LAW_PLUGIN { vfsim::RegisterLaw<MyParams, MyLaw>("my_law", "one line for the docs"); }
//
// Build it as a MODULE library linked to `vfsim::plugin` only (the headers:
// the code it calls is the host's). The ABI rule: a plugin runs only in the
// vfsim version it was built against; another version refuses it by a
// version check before any of its code runs, and a rebuild is the fix.
//
// Loading a plugin runs its code, so a scenario file alone never loads one:
// `control.plugin: liblaw.so` (relative to the file) loads only a library the
// command line allows, `--plugin PATH` (which loads it at once) or one of the
// paths in $VFSIM_PLUGINS (colon-separated). tools/scenario/law_plugins.h is
// the host's side.
#pragma once

#include <cstring>

#include "tools/scenario/law_registry.h"

#ifndef VFSIM_PLUGIN_BUILT_FOR
#error "build a law plugin against vfsim's CMake target vfsim::plugin, which defines VFSIM_PLUGIN_BUILT_FOR"
#endif

// The version it was built for, as bytes in the file's own ELF section
// VFSIM_PLUGIN_SECTION: the host reads that section before it loads the
// library, so nothing of a plugin for another version runs, not even its
// static constructors. One mark per library: a library whose section holds
// two (two VFSIM_LAW_PLUGINs, or a decoy) is refused; the mark's text
// anywhere else in the file is not read.
#define VFSIM_PLUGIN_MARK "vfsim law plugin, built for vfsim "
#define VFSIM_PLUGIN_SECTION ".vfsim_plugin_mark"
#if defined(__has_attribute)
#if __has_attribute(retain)
#define VFSIM_PLUGIN_RETAIN __attribute__((retain))
#endif
#endif
#ifndef VFSIM_PLUGIN_RETAIN
#define VFSIM_PLUGIN_RETAIN
#endif

// The one exported function. The host passes its version; the plugin returns
// null once it has registered its laws, or the version it was built for (and
// registers nothing) when the two differ. RegisterLaw's errors (a name taken)
// reach the host as exceptions.
#define VFSIM_LAW_PLUGIN                                                                                 \
  __attribute__((used, section(VFSIM_PLUGIN_SECTION))) VFSIM_PLUGIN_RETAIN static const char              \
      vfsim_plugin_mark[] = VFSIM_PLUGIN_MARK VFSIM_PLUGIN_BUILT_FOR;                                    \
  static void VfsimPluginRegisterLaws();                                                                 \
  extern "C" __attribute__((visibility("default"))) const char* vfsim_plugin_register(const char* host) { \
    if (std::strcmp(host, VFSIM_PLUGIN_BUILT_FOR) != 0) return VFSIM_PLUGIN_BUILT_FOR;                   \
    VfsimPluginRegisterLaws();                                                                           \
    return nullptr;                                                                                      \
  }                                                                                                      \
  static void VfsimPluginRegisterLaws()

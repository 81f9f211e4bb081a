// The host's side of law plugins (tools/scenario/law_plugin.h is the
// plugin's): which libraries may be loaded, and loading them once each.
// A library is loaded with RTLD_NOW (a symbol it needs and the host lacks is
// an error at load, not a crash later) and never unloaded: the laws it
// registered live in it.
#pragma once

#include <string>
#include <vector>

namespace vfsim {

// The environment variable of allowed plugin paths, colon-separated.
inline constexpr const char* kPluginAllowEnv = "VFSIM_PLUGINS";

// The command line allows `path` (--plugin, vfsim.load_plugin).
void AllowPlugin(const std::string& path);
// Whether `path` is allowed: by AllowPlugin or by $VFSIM_PLUGINS (paths
// compared after resolving symbolic links and `..`).
bool PluginAllowed(const std::string& path);
// Loads an allowed plugin and registers its laws; again: nothing. `where`
// opens every message ("file:line: control.plugin" or "--plugin"). Throws
// InputError when it is not allowed (saying how to allow it), cannot be
// loaded, is not a vfsim plugin, was built for another vfsim version, or
// registers a law name that is taken.
void LoadPlugin(const std::string& path, const std::string& where);
// The plugins loaded, canonical paths, in the order loaded.
std::vector<std::string> LoadedPlugins();
// The vfsim version a loaded plugin's mark names ("" if `path` is not loaded).
std::string LoadedPluginBuiltFor(const std::string& path);

}  // namespace vfsim

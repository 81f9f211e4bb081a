// Law plugins: the allow-list and dlopen.
#include "tools/scenario/law_plugins.h"

#include <dlfcn.h>
#include <elf.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <filesystem>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "tools/scenario/law_registry.h"
#include "tools/scenario/scenario_reader.h"

namespace vfsim {

namespace fs = std::filesystem;

namespace {

struct Plugins {
  std::mutex mutex;
  std::vector<std::string> allowed, loaded;
  std::vector<std::string> built_for;  // loaded's marks, in its order
};

Plugins& State() {
  static Plugins p;
  return p;
}

std::string Canonical(const std::string& path) {
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(fs::absolute(path), ec);
  return ec ? fs::absolute(path).lexically_normal().string() : c.string();
}

bool Contains(const std::vector<std::string>& v, const std::string& s) {
  for (const std::string& x : v)
    if (x == s) return true;
  return false;
}

bool AllowedLocked(const Plugins& p, const std::string& canonical) {
  if (Contains(p.allowed, canonical)) return true;
  const char* env = std::getenv(kPluginAllowEnv);
  if (!env) return false;
  std::string list = env;
  for (std::size_t start = 0; start <= list.size();) {
    const std::size_t end = std::min(list.find(':', start), list.size());
    const std::string entry = list.substr(start, end - start);
    if (!entry.empty() && Canonical(entry) == canonical) return true;
    start = end + 1;
  }
  return false;
}

using RegisterFn = const char* (*)(const char*);

// VFSIM_PLUGIN_MARK and VFSIM_PLUGIN_SECTION of tools/scenario/law_plugin.h
// (which a host does not include: it needs VFSIM_PLUGIN_BUILT_FOR).
constexpr const char* kMark = "vfsim law plugin, built for vfsim ";
constexpr const char* kMarkSection = ".vfsim_plugin_mark";

// The contents of every section of a 64-bit little-endian ELF file named
// `name`, read from the bytes alone (nothing loaded); nullopt if the bytes are
// no such ELF file or its section table lies outside them.
std::optional<std::vector<std::string>> ElfSections(const std::string& bytes, const std::string& name) {
  const auto fits = [&](std::uint64_t off, std::uint64_t len) { return off <= bytes.size() && len <= bytes.size() - off; };
  Elf64_Ehdr eh;
  if (!fits(0, sizeof eh)) return std::nullopt;
  std::memcpy(&eh, bytes.data(), sizeof eh);
  if (std::memcmp(eh.e_ident, ELFMAG, SELFMAG) != 0 || eh.e_ident[EI_CLASS] != ELFCLASS64 ||
      eh.e_ident[EI_DATA] != ELFDATA2LSB || eh.e_shentsize != sizeof(Elf64_Shdr) || eh.e_shstrndx >= eh.e_shnum ||
      !fits(eh.e_shoff, std::uint64_t{eh.e_shnum} * sizeof(Elf64_Shdr)))
    return std::nullopt;
  const auto header = [&](std::size_t i) {
    Elf64_Shdr sh;
    std::memcpy(&sh, bytes.data() + eh.e_shoff + i * sizeof sh, sizeof sh);
    return sh;
  };
  const Elf64_Shdr names = header(eh.e_shstrndx);
  if (!fits(names.sh_offset, names.sh_size)) return std::nullopt;
  std::vector<std::string> found;
  for (std::size_t i = 0; i < eh.e_shnum; ++i) {
    const Elf64_Shdr sh = header(i);
    if (sh.sh_name >= names.sh_size) return std::nullopt;
    const char* n = bytes.data() + names.sh_offset + sh.sh_name;
    if (std::strncmp(n, name.c_str(), names.sh_size - sh.sh_name) != 0 || sh.sh_type == SHT_NOBITS) continue;
    if (!fits(sh.sh_offset, sh.sh_size)) return std::nullopt;
    found.push_back(bytes.substr(sh.sh_offset, sh.sh_size));
  }
  return found;
}

}  // namespace

void AllowPlugin(const std::string& path) {
  Plugins& p = State();
  std::lock_guard<std::mutex> lock(p.mutex);
  const std::string c = Canonical(path);
  if (!Contains(p.allowed, c)) p.allowed.push_back(c);
}

bool PluginAllowed(const std::string& path) {
  Plugins& p = State();
  std::lock_guard<std::mutex> lock(p.mutex);
  return AllowedLocked(p, Canonical(path));
}

void LoadPlugin(const std::string& path, const std::string& where) {
  Plugins& p = State();
  std::lock_guard<std::mutex> lock(p.mutex);
  const std::string c = Canonical(path);
  if (Contains(p.loaded, c)) return;
  if (!AllowedLocked(p, c))
    throw InputError(where + ": " + path +
                     ": loading a plugin runs its code, so a scenario file alone never loads one (allowed: `--plugin " +
                     path + "` on the command line, vfsim.load_plugin(path) in Python, or the path in $" +
                     kPluginAllowEnv + ")");
  if (!fs::is_regular_file(c)) throw InputError(where + ": " + path + ": no such file (allowed: a law plugin, .so)");
  // The version it was built for, read from the file before it is loaded.
  std::string bytes;
  {
    std::ifstream in(c, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  // The mark, from its section only: one section, one mark in it.
  const std::optional<std::vector<std::string>> sections = ElfSections(bytes, kMarkSection);
  std::string section;
  for (const std::string& s : sections ? *sections : std::vector<std::string>()) section += s;
  const std::size_t mark = section.find(kMark);
  if (mark == std::string::npos)
    throw InputError(where + ": " + path + ": not a vfsim law plugin" +
                     (sections ? " (no " + std::string(kMarkSection) + " section with its mark)" : " (not an ELF library)") +
                     " (allowed: a library made with VFSIM_LAW_PLUGIN, tools/scenario/law_plugin.h, of this vfsim)");
  if (section.find(kMark, mark + 1) != std::string::npos)
    throw InputError(where + ": " + path + ": holds more than one vfsim mark in its " + kMarkSection +
                     " section, so what it was built for is not one thing (allowed: one VFSIM_LAW_PLUGIN per library)");
  const std::size_t from = mark + std::strlen(kMark), end = section.find('\0', from);
  const std::string built_for = section.substr(from, std::min<std::size_t>(end, from + 64) - from);
  if (built_for != VFSIM_VERSION)
    throw InputError(where + ": " + path + ": built for vfsim " + built_for + ", this is vfsim " + VFSIM_VERSION +
                     " (allowed: a plugin built against the same vfsim version; rebuild it)");
  void* handle = dlopen(c.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    throw InputError(where + ": " + path + ": cannot be loaded (" + (why ? why : "unknown") +
                     ") (allowed: a law plugin built against this vfsim's package)");
  }
  const auto fn = reinterpret_cast<RegisterFn>(dlsym(handle, "vfsim_plugin_register"));
  if (!fn) {
    dlclose(handle);  // none of its code has run
    throw InputError(where + ": " + path +
                     ": not a vfsim law plugin, it exports no vfsim_plugin_register (allowed: a library made with "
                     "VFSIM_LAW_PLUGIN, tools/scenario/law_plugin.h)");
  }
  const char* refused = nullptr;
  try {
    const PluginRegistration its_laws(c);
    refused = fn(VFSIM_VERSION);
  } catch (const std::exception& e) {
    // Its laws may be half registered: the library stays loaded.
    p.loaded.push_back(c);
    p.built_for.resize(p.loaded.size());
    throw InputError(where + ": " + path + ": its registration failed: " + e.what());
  }
  if (refused)  // its mark and its code disagree: it registered nothing
    throw InputError(where + ": " + path + ": built for vfsim " + std::string(refused) + ", this is vfsim " +
                     VFSIM_VERSION + " (allowed: a plugin built against the same vfsim version; rebuild it)");
  p.loaded.push_back(c);
  p.built_for.resize(p.loaded.size());
  p.built_for.back() = built_for;
}

std::string LoadedPluginBuiltFor(const std::string& path) {
  Plugins& p = State();
  std::lock_guard<std::mutex> lock(p.mutex);
  const std::string c = Canonical(path);
  for (std::size_t i = 0; i < p.loaded.size(); ++i)
    if (p.loaded[i] == c) return i < p.built_for.size() ? p.built_for[i] : "";
  return "";
}

std::vector<std::string> LoadedPlugins() {
  Plugins& p = State();
  std::lock_guard<std::mutex> lock(p.mutex);
  return p.loaded;
}

}  // namespace vfsim

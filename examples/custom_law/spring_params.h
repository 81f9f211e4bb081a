// The spring law's parameters, declared once: key, default (the struct's),
// bounds, unit and meaning, for the loader, the resolved scenario.yaml and
// the docs. Shared by the plugin (plugin.cc) and the program (main.cc).
#pragma once

#include "spring_to_path.h"
#include "tools/scenario/archive.h"

inline void Serialize(vfsim::Archive* a, SpringParams* p) {
  a->Number("stiffness_per_s", &p->stiffness_per_s, 0, 100, "1/s", "the spring: pull = k e_V");
  a->Number("max_pull_mps", &p->max_pull_mps, 1e-4, 0.1, "m/s", "the pull's linear speed is capped here");
}

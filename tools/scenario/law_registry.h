// Control laws by name, for `control.law`. A law is a Controller (controller/
// controller.h) made from the scenario's fixture and common control settings
// (gains, limits, dead-band: ControllerConfig) and its own parameters, which
// it declares through the scenario schema (tools/scenario/schema.h) under
// `control.<law name>`: the same checks, defaults, documentation and
// `file:line: key` messages as every other field. The paper's laws are
// registered as `paper` (control.mode picks which); a program registers its
// own before loading scenarios (examples/custom_law/).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "controller/admittance_controller.h"
#include "controller/controller.h"
#include "controller/virtual_fixture.h"
#include "tools/scenario/archive.h"

namespace vfsim {

// One law with its parameters: a fresh copy holds the defaults; reading a
// scenario fills them; Make builds a controller for one run.
class LawDefinition {
 public:
  virtual ~LawDefinition() = default;
  // Declares (and, reading, sets) the law's own parameters.
  virtual void Serialize(Archive* a) = 0;
  // Throws ParameterError (with a scenario key) on what only the law can check.
  virtual std::unique_ptr<Controller> Make(const VirtualFixture& fixture, const ControllerConfig& config) const = 0;
  // A copy with the default parameters.
  virtual std::unique_ptr<LawDefinition> Fresh() const = 0;
  // Whether the law has parameters of its own (a `control.<name>` block).
  virtual bool has_parameters() const = 0;
};

namespace law_detail {
// The user's `Serialize(Archive*, Params*)`, found by argument-dependent lookup
// (LawOf's own member of that name would hide it).
template <typename Params>
void SerializeParams(Archive* a, Params* p) {
  Serialize(a, p);
}
}  // namespace law_detail

// A law from a parameter struct (default-constructible; a free function
// `void Serialize(Archive*, Params*)` declares it) and a Controller with a
// constructor (const VirtualFixture&, const ControllerConfig&, const Params&).
template <typename Params, typename Law>
class LawOf final : public LawDefinition {
 public:
  void Serialize(Archive* a) override { law_detail::SerializeParams(a, &params_); }
  std::unique_ptr<Controller> Make(const VirtualFixture& fixture, const ControllerConfig& config) const override {
    return std::make_unique<Law>(fixture, config, params_);
  }
  std::unique_ptr<LawDefinition> Fresh() const override { return std::make_unique<LawOf>(); }
  bool has_parameters() const override { return true; }
  const Params& params() const { return params_; }

 private:
  Params params_;
};

struct RegisteredLaw {
  std::string name;  // control.law
  std::string doc;   // one line, for the documentation
  std::shared_ptr<const LawDefinition> prototype;
  std::string plugin;  // the plugin that registered it (its canonical path), or empty
};

// While one lives, the laws registered are the plugin's (LoadPlugin's).
class PluginRegistration {
 public:
  explicit PluginRegistration(const std::string& plugin_path);
  ~PluginRegistration();
  PluginRegistration(const PluginRegistration&) = delete;
  PluginRegistration& operator=(const PluginRegistration&) = delete;
};

// Adds a law (before scenarios are loaded; not thread-safe against loading).
// Throws std::invalid_argument if the name is taken or not a plain name.
void RegisterLaw(const std::string& name, const std::string& doc, std::unique_ptr<LawDefinition> prototype);
template <typename Params, typename Law>
void RegisterLaw(const std::string& name, const std::string& doc) {
  RegisterLaw(name, doc, std::make_unique<LawOf<Params, Law>>());
}

// Every law, `paper` first, then in the order registered.
std::vector<RegisteredLaw> Laws();
// The law of that name, or null.
const RegisteredLaw* FindLaw(const std::string& name);

}  // namespace vfsim

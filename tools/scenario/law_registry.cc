// The laws by name; the paper's are built in.
#include "tools/scenario/law_registry.h"

#include <deque>
#include <mutex>
#include <stdexcept>

namespace vfsim {

namespace {

// The paper's laws: their parameters are the common control.* fields.
class PaperLaws final : public LawDefinition {
 public:
  void Serialize(Archive*) override {}
  std::unique_ptr<Controller> Make(const VirtualFixture& fixture, const ControllerConfig& config) const override {
    return std::make_unique<AdmittanceController>(fixture, config);
  }
  std::unique_ptr<LawDefinition> Fresh() const override { return std::make_unique<PaperLaws>(); }
  bool has_parameters() const override { return false; }
};

std::mutex& Mutex() {
  static std::mutex m;
  return m;
}

// A deque: FindLaw's pointers stay valid as laws are added.
std::deque<RegisteredLaw>& Registry() {
  static std::deque<RegisteredLaw> laws{
      {"paper", "the paper's laws: Eq. 6 (none), 16 (manual), 18 (autonomous) or Sec. 6's combination, by `mode`",
       std::make_shared<PaperLaws>(), ""}};
  return laws;
}

// The plugin registering now (PluginRegistration), under Mutex().
std::string& Registering() {
  static std::string path;
  return path;
}

}  // namespace

PluginRegistration::PluginRegistration(const std::string& plugin_path) {
  std::lock_guard<std::mutex> lock(Mutex());
  Registering() = plugin_path;
}

PluginRegistration::~PluginRegistration() {
  std::lock_guard<std::mutex> lock(Mutex());
  Registering().clear();
}

void RegisterLaw(const std::string& name, const std::string& doc, std::unique_ptr<LawDefinition> prototype) {
  if (name.empty() || name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos)
    throw std::invalid_argument("law name '" + name + "' (allowed: lower-case letters, digits and _)");
  if (!prototype) throw std::invalid_argument("law '" + name + "': no definition");
  std::lock_guard<std::mutex> lock(Mutex());
  for (const RegisteredLaw& l : Registry())
    if (l.name == name) throw std::invalid_argument("law '" + name + "' is registered already");
  Registry().push_back({name, doc, std::shared_ptr<const LawDefinition>(std::move(prototype)), Registering()});
}

std::vector<RegisteredLaw> Laws() {
  std::lock_guard<std::mutex> lock(Mutex());
  return {Registry().begin(), Registry().end()};
}

const RegisteredLaw* FindLaw(const std::string& name) {
  std::lock_guard<std::mutex> lock(Mutex());
  for (const RegisteredLaw& l : Registry())
    if (l.name == name) return &l;
  return nullptr;
}

}  // namespace vfsim

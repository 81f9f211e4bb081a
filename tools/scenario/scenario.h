// A scenario: everything about one run, loaded from YAML with every field
// checked; each field is declared once in tools/scenario/scenario_schema.cc, and
// scenarios/README.md's table is generated from it (`vfsim schema --markdown`).
// A file holds one scenario, or a `base` with named `scenarios` that override
// it. --set key=value overrides any field. Loading also checks what only the
// model can tell: the model loads, the start and target are reachable, the
// fixture is not degenerate. Anything wrong is an InputError naming the file,
// line, key and allowed values.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "controller/admittance_controller.h"
#include "sim/closed_loop.h"
#include "sim/robot_model.h"
#include "tools/scenario/law_registry.h"
#include "tools/scenario/scenario_reader.h"

namespace vfsim {

// Where a scenario came from: the SHA-256 of its file as read, of its model's
// MJCF and of its tool's (empty: no tool). In every summary.json.
struct Provenance {
  std::string scenario_sha256, model_sha256, tool_sha256;
  // The law plugin's file and the vfsim version its mark names (empty: no plugin).
  std::string plugin_sha256, plugin_built_for;
};

struct Scenario {
  std::string name;
  std::string file;          // where it was read from
  double duration_s = 20;
  std::uint64_t seed = 1;

  std::string model_path;    // resolved
  std::string tool_path;     // resolved; empty: the socket left empty
  std::optional<Transform> ee_tcp;  // Eq. (9), if stated
  RobotNames robot_names;    // robot.names: what the model's elements are called
  std::vector<TissueSpec> tissue;  // tissue.geoms: set on the model as it loads

  Transform target;          // T_B_tar
  VecJ q0;  // one per joint: the start, solved by IK if given as a TCP pose
  // The fixture's units about the target (fixture.units()), built and
  // checked once at load.
  VirtualFixture fixture{{}};
  // D's columns (Eq. 2) in the base frame with the TCP at its start, a path
  // fixture's tangent at the start's closest point first: summary.json's
  // fixture.D_base. Computed at load; empty for a Scenario built by hand.
  std::vector<Vec6> fixture_D_start_B;
  ControllerConfig control;
  // control.law and its parameters (tools/scenario/law_registry.h); null: the
  // paper's laws (a Scenario built by hand).
  std::string law_name = "paper";
  std::string plugin_path;  // the plugin of the law (absolute; empty: none), loaded by LoadScenario
  std::string law_from;     // a law given in code in its place: where from ("python"); empty: the scenario's
  std::string law_code_sha256;  // that law's source file's SHA-256; empty with law_from: unhashed
  std::shared_ptr<const LawDefinition> law;
  std::optional<HandSpec> hand;
  LoopConfig loop;
  bool record_ticks = true;
  std::string record_format = "csv";  // "csv": ticks.csv; "npy": ticks.npy and ticks.npy.json

  YAML::Node resolved;       // every field, defaults filled: scenario.yaml
  // The model, loaded once while checking the scenario (the EE->TCP transform
  // applied); shared read-only by whatever runs it.
  std::shared_ptr<const RobotModel> robot;
  Provenance provenance;  // empty for a Scenario built by hand
};

// The names in a file with `scenarios:`; empty for a single-scenario file.
std::vector<std::string> ScenarioNames(const std::string& file);

// An assignment key=value and the flag it came from, for messages.
struct Override {
  std::string flag;        // "--vary", "--trials", ...
  std::string assignment;  // "control.k_d=0.5"
};

// Loads one scenario (name: one of ScenarioNames, or "" for a single-scenario
// file), applying the --set overrides. `first` (a sweep point's varied values
// and seed) take precedence over them. Throws InputError.
Scenario LoadScenario(const std::string& file, const std::string& name,
                      const std::vector<std::string>& sets, const std::vector<Override>& first = {});

// The model of a scenario: the one loaded with it, or (a Scenario built by
// hand) loaded now, with its EE->TCP transform applied.
std::shared_ptr<const RobotModel> LoadRobot(const Scenario& s);

// The rpy convention of the paper, read as R = Rz(yaw) Ry(pitch) Rx(roll)
// for rpy = [roll, pitch, yaw].
Mat3 RpyToMatrix(const Vec3& rpy_rad);

// Where the project's models/ folder is: $VFSIM_MODELS, else the source
// tree's, else the installed one (share/vfsim/models).
std::string ModelsDir();

}  // namespace vfsim

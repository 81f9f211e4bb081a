// The scenario format's fields, each declared once (tools/scenario/schema.h): what a
// scenario file says, before the model is consulted. LoadScenario reads a
// ScenarioFields through Serialize, then resolves what needs the model (the
// start by IK, the fixture against the target); `vfsim schema` documents it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "controller/admittance_controller.h"
#include "controller/boundary.h"
#include "controller/path.h"
#include "controller/surface.h"
#include "sim/closed_loop.h"
#include "tools/scenario/law_registry.h"
#include "tools/scenario/schema.h"

namespace vfsim {

// {p_mm, rpy_deg} in the file; SI here.
struct PoseFields {
  Vec3 p_m = Vec3::Zero();
  Vec3 rpy_rad = Vec3::Zero();
};

struct ScenarioFields {
  std::string kind = "scenario";  // what the file is (tools/scenario/file_kind.h)
  std::string name;  // default: the file stem or the variant's name (set before reading)
  double duration_s = 20;
  long seed = 1;
  std::string model = "pa10.xml";
  std::string tool = "none";
  std::optional<PoseFields> ee_tcp;
  RobotNames robot_names;
  PoseFields target = PaperTarget();
  Eigen::VectorXd ik_seed_rad = PaperIkSeed();  // one per joint (checked against the model)
  std::optional<Eigen::VectorXd> joints_rad;
  std::optional<PoseFields> start_tcp;
  std::vector<VirtualUnit> units;
  std::optional<PathSpec> path;             // fixture.path
  std::optional<SurfaceSpec> surface;       // fixture.surface
  std::vector<BoundarySpec> boundaries;     // fixture.boundaries
  std::vector<TissueSpec> tissue;           // tissue.geoms
  ErrorAngle error_angle = ErrorAngle::kFull;  // fixture.error_angle
  OrientationError orientation_error = OrientationError::kNearest;  // fixture.orientation_error
  std::string law = "paper";                // control.law
  std::shared_ptr<LawDefinition> law_def;   // its parameters, as read
  ControllerConfig control;
  bool hand_enabled = true;
  HandSpec hand;
  std::string hand_replay_csv;  // hand.replay.file, as written (read by the loader)
  std::vector<bool> pivot_given;  // per hand.script segment: rotate's pivot_mm stated
  LoopConfig loop;
  std::string track_csv;  // target.motion.track_csv, as written (read by the loader)
  bool record_ticks = true;
  std::string record_format = "csv";  // record.format: csv or npy

  // The paper's TCP at the target (Sec. 5.1) and an IK seed on its branch.
  static PoseFields PaperTarget();
  static Eigen::VectorXd PaperIkSeed();
};

void Serialize(Archive* a, ScenarioFields* s);
void Serialize(Archive* a, ControllerConfig* c);
void Serialize(Archive* a, SensorConfig* c);
void Serialize(Archive* a, HandEffort* e);
void Serialize(Archive* a, HandPerception* p);

// Every field of the format, from Serialize over the defaults.
FieldDoc ScenarioSchema();

}  // namespace vfsim

// Every field of a scenario: key, unit, bounds, meaning; the struct's value
// is the default. The order here is the order of the resolved scenario.yaml.
#include "tools/scenario/scenario_schema.h"

#include <algorithm>

#include <iterator>

#include <sstream>

#include "controller/units.h"

namespace vfsim {

namespace {


void Serialize(Archive* a, PoseFields* p) {
  Vec3Field(a, "p_mm", &p->p_m, -3000, 3000, "mm", "position in the base frame", Conv::kMm);
  Vec3Field(a, "rpy_deg", &p->rpy_rad, -360, 360, "deg", "orientation, R = Rz(yaw) Ry(pitch) Rx(roll)", Conv::kDeg);
}

void Serialize(Archive* a, VirtualUnit* u, int index) {
  EnumField(a, "kind", &u->kind, kUnitKindNames, "l or a of Eq. 1");
  EnumField(a, "frame", &u->frame, kUnitFrameNames, "the frame `direction` is given in");
  if (a->reading() && !a->Has("direction")) a->Fail("direction", "missing", "a 3-vector in the unit's frame");
  Eigen::VectorXd d = u->direction;
  a->RequiredNumbers("direction", 3, &d, -1e6, 1e6, "", "a non-zero 3-vector, any length");
  u->direction = Vec3(d[0], d[1], d[2]);
  u->name = index < 0 ? "" : (u->kind == UnitKind::kLinear ? "l" : "a") + std::to_string(index + 1);
  a->Text("name", &u->name, "in messages", "`l1`, `a1`, ...");
}

// A non-zero 3-vector in the base frame.
void Direction(Archive* a, const char* key, Vec3* v, const char* doc) {
  Vec3Field(a, key, v, -1e6, 1e6, "", (std::string(doc) + ": a non-zero 3-vector in the base frame").c_str());
  if (a->reading() && v->norm() < 1e-9) a->Fail(key, "zero length", "a non-zero 3-vector in the base frame");
}

void Count(Archive* a, int* count) {
  long n = *count;
  a->Integer("count", &n, 1, 1000, "", "how many times, out and back");
  *count = static_cast<int>(n);
}

void Serialize(Archive* a, HandSegment* s, bool* pivot_given) {
  a->OneOf({
      {ToString(HandMotion::kStroke), "out along `direction` by the amplitude (± for the side) and back, cosine profile with that peak speed",
       [&](Archive* r) {
         s->motion = HandMotion::kStroke;
         Direction(r, "direction", &s->direction_B, "the stroke's direction");
         r->Number("amplitude_mm", &s->amplitude_m, -2000, 2000, "mm", "how far out (not 0)", Conv::kMm);
         if (r->reading() && s->amplitude_m == 0) r->Fail("amplitude_mm", "zero", "non-zero, -2000 .. 2000 mm");
         r->Number("speed_mps", &s->speed_mps, 1e-4, 2, "m/s", "peak speed");
         Count(r, &s->count);
       }},
      {ToString(HandMotion::kRotate), "turn about `axis` through the pivot and back", [&](Archive* r) {
         s->motion = HandMotion::kRotate;
         Direction(r, "axis", &s->axis_B, "the rotation axis");
         Eigen::VectorXd pivot = s->pivot_B;
         *pivot_given = r->OptionalNumbers("pivot_mm", 3, &pivot, -3000, 3000, "mm", "the pivot, base frame",
                                           "the start TCP", Conv::kMm);
         if (*pivot_given) s->pivot_B = Vec3(pivot[0], pivot[1], pivot[2]);
         r->Number("angle_deg", &s->angle_rad, -3600, 3600, "deg", "how far (not 0)", Conv::kDeg);
         if (r->reading() && s->angle_rad == 0) r->Fail("angle_deg", "zero", "non-zero, -3600 .. 3600 deg");
         r->Number("angular_speed_dps", &s->angular_speed_radps, 0.01, 720, "deg/s", "peak angular speed", Conv::kDeg);
         Count(r, &s->count);
       }},
      {ToString(HandMotion::kHold), "keep the grip where it is", [&](Archive* r) {
         s->motion = HandMotion::kHold;
         r->Number("duration_s", &s->duration_s, 1e-3, 36000, "s", "how long");
       }},
      {ToString(HandMotion::kRelease), "let go of the handle: no force or moment at all (no grip, no forearm weight, no tremor)",
       [&](Archive* r) {
         s->motion = HandMotion::kRelease;
         r->Number("duration_s", &s->duration_s, 1e-3, 36000, "s", "how long");
       }},
      {ToString(HandMotion::kPush), "push with a fixed wrench on top of the impedance (beyond the sensor's range, for fault drills)",
       [&](Archive* r) {
         s->motion = HandMotion::kPush;
         r->Number("duration_s", &s->duration_s, 1e-3, 36000, "s", "how long");
         Vec3 f = s->wrench_B.head<3>(), tau = s->wrench_B.tail<3>();
         Vec3Field(r, "force_N", &f, -2000, 2000, "N", "the force, base frame");
         Vec3Field(r, "torque_Nm", &tau, -100, 100, "N m", "the torque, base frame");
         s->wrench_B = Stack(f, tau);
       }},
  });
}

void Serialize(Archive* a, PathSpec* p) {
  EnumField(a, "frame", &p->frame, kUnitFrameNames,
            "the waypoints' frame: base (the path stays put) or target (it moves with the target)",
            {UnitFrame::kBase, UnitFrame::kTarget});
  a->Bool("smooth", &p->smooth, "true: a Catmull-Rom curve through the waypoints; false: the polyline");
  a->Number("corner_blend_mm", &p->corner_blend_m, 0, 1000, "mm",
            "a polyline's tangent turns over this much arc length each side of a corner (0: sharp corners)",
            Conv::kMm);
  a->List("waypoints", "the path's waypoints, in order: at least 2, consecutive ones apart",
          [&](Archive* e, int index) {
            Eigen::VectorXd w(3);
            e->RequiredNumbers("p_mm", 3, &w, -3000, 3000, "mm", "a waypoint, in the path's frame");
            if (index >= 0) p->waypoints_m.push_back(Vec3(ToStruct(w[0], Conv::kMm), ToStruct(w[1], Conv::kMm),
                                                          ToStruct(w[2], Conv::kMm)));
          });
}

void Serialize(Archive* a, BoundarySpec* b) {
  EnumField(a, "shape", &b->shape, kBoundaryShapeNames,
            "the region: the half-space (x - point) . normal > 0, the ball, the infinite cylinder about axis, or "
            "the solid a closed mesh geom of the model bounds (geom)");
  EnumField(a, "side", &b->side, kBoundarySideNames,
            "keep_out forbids the region, keep_in allows only it");
  EnumField(a, "frame", &b->frame, kUnitFrameNames,
            "the frame of point, normal and axis: base, or target (the boundary moves with it)",
            {UnitFrame::kBase, UnitFrame::kTarget});
  Vec3Field(a, "point_mm", &b->point_m, -3000, 3000, "mm", "a point of the plane, the centre, or a point of the axis",
            Conv::kMm);
  Vec3Field(a, "normal", &b->normal, -1e6, 1e6, "", "half-space: its normal, into the region (any length)");
  Vec3Field(a, "axis", &b->axis, -1e6, 1e6, "", "cylinder: its axis (any length)");
  a->Number("radius_mm", &b->radius_m, 0.001, 3000, "mm", "sphere, cylinder: the radius", Conv::kMm);
  a->Number("influence_mm", &b->influence_m, 0.001, 1000, "mm",
            "the admittance toward the boundary falls linearly to zero over this distance from it", Conv::kMm);
  a->Text("geom", &b->geom,
          "mesh: the model's mesh geom (fixed in the world) whose closed mesh, where the geom is, bounds the "
          "region; frame target: it moves with the target from where the target starts (models/anatomy/)");
  a->Number("clearance_mm", &b->clearance_m, 0, 100, "mm",
            "the tool's radius about the TCP (a drill bit's): its surface, not the TCP, keeps out of (or in) the "
            "region, and every distance reported is from it", Conv::kMm);
  a->Number("shaft_mm", &b->shaft_m, 0, 1000, "mm",
            "the tool's shaft held too: the segment this long from the TCP back along the tool's axis (the TCP "
            "frame's -z), as balls of the clearance spaced by it (0.5 mm at the least, 64 at the most); 0: the "
            "tip alone", Conv::kMm);
  a->Bool("enforce", &b->enforce,
          "false: the region is only watched (contacts recorded, the motion not limited): how near a law comes "
          "to it on its own");
}

void Serialize(Archive* a, SurfaceSpec* f) {
  RequiredText(a, "geom", &f->geom,
               "the model's mesh geom (fixed in the world) whose closed mesh, where the geom is, is the surface; "
               "frame target: it moves with the target from where the target starts (models/anatomy/)");
  EnumField(a, "frame", &f->frame, kUnitFrameNames, "base (the surface stays put), or target (it moves with it)",
            {UnitFrame::kBase, UnitFrame::kTarget});
  a->Number("offset_mm", &f->offset_m, 0, 100, "mm",
            "the TCP is guided this far outside the surface (a probe's or a burr's radius)", Conv::kMm);
}

void Serialize(Archive* a, TargetMotion* m) {
  Vec3Field(a, "amplitude_mm", &m->amplitude_m, -500, 500, "mm", "p(t) = p_0 + amplitude sin(2 pi t / period)",
            Conv::kMm);
  a->Number("period_s", &m->period_s, 0.1, 3600, "s", "the motion's period (breathing: 3 .. 6 s)");
  a->Number("nav_rate_hz", &m->nav_rate_hz, 0, 1000, "Hz (0: exact)",
            "the navigation system's measurement rate; 0: the controller sees the true target");
  a->Number("nav_latency_s", &m->nav_latency_s, 0, 1, "s", "each measurement reaches the controller this late");
  a->Number("nav_noise_mm", &m->nav_noise_m, 0, 10, "mm", "white noise per axis on each measurement", Conv::kMm);
}

// target.motion's recorded track: read by the loader (tools/scenario/scenario.cc).
void SerializeTrack(Archive* a, std::string* track_csv) {
  a->Text("track_csv", track_csv,
          "a recorded track instead of the sine: a CSV `t_s,x_mm,y_mm,z_mm` of the target's offsets, relative to the "
          "scenario file; its rows are the navigation's samples (its own rate), nav_latency_s and nav_noise_mm apply",
          "none");
}

void Serialize(Archive* a, HandImpedance* h) {
  a->Number("stiffness_N_per_m", &h->stiffness_N_per_m, 1, 1e5, "N/m", "the grip's spring");
  a->HumanRange("stiffness_N_per_m", 100, 1000, "a relaxed to moderately co-contracted arm holding a handle");
  a->Number("damping_Ns_per_m", &h->damping_Ns_per_m, 0, 1e4, "N s/m", "the grip's damper");
  a->HumanRange("damping_Ns_per_m", 5, 40, "the arm's damping at those stiffnesses");
  a->Number("rot_stiffness_Nm_per_rad", &h->rot_stiffness_Nm_per_rad, 0.01, 1e3, "N m/rad", "the wrist's spring");
  a->HumanRange("rot_stiffness_Nm_per_rad", 1, 10, "wrist and fingers on a grip");
  a->Number("rot_damping_Nms_per_rad", &h->rot_damping_Nms_per_rad, 0, 1e2, "N m s/rad", "the wrist's damper");
  a->HumanRange("rot_damping_Nms_per_rad", 0.05, 0.5, "the wrist's damping at those stiffnesses");
}

void Serialize(Archive* a, HandImperfections* m) {
  a->Number("off_axis_force_N", &m->off_axis_force_N, 0, 50, "N", "peak of a slow force across the motion");
  a->HumanRange("off_axis_force_N", 0, 2, "pushing along a line is never exactly along it");
  a->Number("off_axis_torque_Nm", &m->off_axis_torque_Nm, 0, 5, "N m", "peak of a slow torque across the rotation axis");
  a->HumanRange("off_axis_torque_Nm", 0, 0.2, "likewise for a turn");
  RangeField(a, "drift_hz", &m->drift_hz_min, &m->drift_hz_max, 0.001, 5, "Hz", "how slowly those wander, [min, max]");
  RangeField(a, "tremor_hz", &m->tremor_hz_min, &m->tremor_hz_max, 0.1, 50, "Hz", "the tremor's band, [min, max]");
  a->Number("tremor_force_N", &m->tremor_force_N, 0, 20, "N", "physiological tremor");
  a->HumanRange("tremor_force_N", 0.05, 0.5, "physiological tremor at 8-12 Hz");
  a->Number("tremor_torque_Nm", &m->tremor_torque_Nm, 0, 2, "N m", "physiological tremor");
  a->HumanRange("tremor_torque_Nm", 0, 0.05, "likewise, as a torque");
  a->Number("variation", &m->variation, 0, 0.9, "fraction", "trial-to-trial ± on amplitude, speed and impedance");
}

void Serialize(Archive* a, HandSpec* h, std::vector<bool>* pivot_given) {
  a->Number("pace", &h->pace, 0.1, 10, "×",
            "the person's pace: every stroke's and rotation's peak speed times this (`sim/README.md`)");
  a->HumanRange("pace", 0.7, 1.4, "a calm hands-on motion, person to person (ours)");
  a->List("script", "segments in order, each one of the kinds below", [&](Archive* e, int index) {
    HandSegment s;
    bool given = false;
    Serialize(e, &s, &given);
    if (index >= 0) h->script.push_back(s), pivot_given->push_back(given);
  });
  a->Child("impedance", "", [&](Archive* c) { Serialize(c, &h->impedance); });
  a->Child("imperfections", "", [&](Archive* c) { Serialize(c, &h->imperfections); });
  a->Child("effort", "", [&](Archive* c) { Serialize(c, &h->effort); });
  a->Child("perception", "", [&](Archive* c) { Serialize(c, &h->perception); });
}

void Serialize(Archive* a, SupervisorThresholds* t) {
  a->Number("pos_manual_mm", &t->pos_manual_m, 0, 1000, "mm", "combined: manual above this", Conv::kMm);
  a->Number("pos_autonomous_mm", &t->pos_autonomous_m, 0, 1000, "mm",
            "combined: autonomous again below this (below `pos_manual_mm`)", Conv::kMm);
  a->Number("ori_manual_deg", &t->ori_manual_rad, 0, 180, "deg", "combined: manual above this", Conv::kDeg);
  a->Number("ori_autonomous_deg", &t->ori_autonomous_rad, 0, 180, "deg",
            "combined: autonomous again below this (below `ori_manual_deg`)", Conv::kDeg);
}

void Serialize(Archive* a, ServoConfig* c) {
  a->Number("bandwidth_hz", &c->bandwidth_hz, 0.1, 500, "Hz", "joint-velocity loop: k_p = M_jj · 2π · this");
  a->Number("integral_corner_hz", &c->integral_corner_hz, 0, 100, "Hz", "k_i = k_p · 2π · this");
  a->Number("velocity_scale_error", &c->velocity_scale_error, 0, 0.5, "fraction",
            "each joint moves at (1 ± ε) of the command, drawn from the seed");
  a->Number("velocity_offset_fraction", &c->velocity_offset_fraction, 0, 0.05, "fraction of the rated speed",
            "each joint's velocity reference is off by a constant, uniform in ± this fraction of the joint's rated "
            "speed, drawn from the seed: the arm creeps when told to stand still (`sim/README.md`)");
}

void Serialize(Archive* a, FaultInjection* f) {
  a->Number("sensor_nan_at_s", &f->sensor_nan_at_s, -1, 36000, "s (-1: never)", "a fault drill: the sensor returns NaN");
  a->Number("qvel_nan_at_s", &f->qvel_nan_at_s, -1, 36000, "s (-1: never)",
            "a fault drill: the simulation state goes bad");
  a->Number("sensor_saturate_at_s", &f->sensor_saturate_at_s, -1, 36000, "s (-1: never)",
            "a fault drill: the sensor reads twice its force range from then on");
  a->Number("target_jump_at_s", &f->target_jump_at_s, -1, 36000, "s (-1: never)",
            "a fault drill: the target moves by `target_jump_mm`, once");
  Vec3Field(a, "target_jump_mm", &f->target_jump_m, -2000, 2000, "mm", "how far the target jumps, in the base frame",
            Conv::kMm);
}

// control: the law, the settings common to every law, then the chosen law's
// own parameters under control.<law> (documented for every registered law).
void SerializeControl(Archive* c, ScenarioFields* s) {
  const std::vector<RegisteredLaw> laws = Laws();
  std::vector<std::string> names;
  for (const RegisteredLaw& l : laws) names.push_back(l.name);
  c->Choice("law", &s->law, names, "the control law (tools/scenario/law_registry.h); `paper`: the paper's, by `mode`");
  c->External("plugin",
              "a law built as a shared library (tools/scenario/law_plugin.h), relative to the file; loaded before "
              "`law` is read, and only when the command line allows it: `--plugin PATH` or $VFSIM_PLUGINS",
              R"({"type": "string"})");
  Serialize(c, &s->control);
  for (const RegisteredLaw& l : laws) {
    std::unique_ptr<LawDefinition> def = l.prototype->Fresh();
    const std::string doc = "parameters of law `" + l.name + "`: " + l.doc;
    if (!c->reading()) {
      if (def->has_parameters()) c->Child(l.name.c_str(), doc.c_str(), [&](Archive* p) { def->Serialize(p); });
      continue;
    }
    if (l.name == s->law) {
      if (def->has_parameters()) c->Child(l.name.c_str(), doc.c_str(), [&](Archive* p) { def->Serialize(p); });
      s->law_def = std::move(def);
    } else if (def->has_parameters() && c->Has(l.name.c_str())) {
      c->Fail(l.name, "parameters of law '" + l.name + "', but control.law is '" + s->law + "'",
              "a block for the chosen law only");
    }
  }
}

}  // namespace

PoseFields ScenarioFields::PaperTarget() {
  return {Vec3(0.621, 0, 0.548), Vec3(-90 * kRadPerDeg, 0, -90 * kRadPerDeg)};
}

Eigen::VectorXd ScenarioFields::PaperIkSeed() {
  Eigen::VectorXd q(6);
  q << 0, 15, 100, 0, -25, -90;
  return q * kRadPerDeg;
}

void Serialize(Archive* a, ControllerConfig* c) {
  EnumField(a, "mode", &c->mode, kCompensationModeNames, "Eq. 6, 16, 18, or Sec. 6's threshold combination");
  double c_U_lin = c->gains.c_U[0], c_U_ang = c->gains.c_U[3], c_V = c->gains.c_V[0];
  a->Number("c_U_linear", &c_U_lin, 0, 1, "(m/s)/N", "c_U on the linear components");
  a->Number("c_U_angular", &c_U_ang, 0, 1, "(rad/s)/(N m)", "c_U on the angular components");
  a->Number("c_V", &c_V, 0, 1, "", "0 hard guidance, 1 none");
  c->gains = AdmittanceGains::LinearAngular(c_U_lin, c_U_ang, c_V);
  Eigen::VectorXd d;
  if (a->OptionalNumbers("C_U", 6, &d, 0, 1, "per component, Eq. 7", "Eq. 7's diagonal, instead of the two c_U",
                         "the two c_U"))
    c->gains.c_U = d;
  if (a->OptionalNumbers("C_V", 6, &d, 0, 1, "per component, Eq. 7", "Eq. 7's diagonal, instead of c_V", "c_V"))
    c->gains.c_V = d;
  a->Number("k_d", &c->k_d, 0, 1, "", "Eq. 15");
  EnumField(a, "manual_coupling", &c->manual_coupling, kManualCouplingNames,
            "one 6-D D_e (Eq. 15 as written) or one per linear/angular block (what the paper's results show; "
            "`controller/README.md`)");
  EnumField(a, "manual_projection", &c->manual_projection, kManualProjectionNames,
            "Eq. 16's P_Ue: the projection onto D_e whatever its size (`exact`, as written), or faded below a push "
            "along U at the dead-band (`banded`), so that a reversal or a block without a preferred direction does "
            "not pass the whole force along e_V (`controller/README.md`)");
  EnumField(a, "manual_error_units", &c->manual_error_units, kManualErrorUnitsNames,
            "the units of e_V inside Eq. 15: a controller working in mm (and degrees) weights the error term 1000× "
            "(and 57.3×) more in D_e");
  a->Number("k_V", &c->k_V_per_s, 0, 1000, "1/s", "Eq. 18");
  a->Child("deadband", "", [&](Archive* b) {
    b->Number("force_N", &c->deadband.force_N, 0, 50, "N",
              "a force below this counts as zero, above it this is subtracted from its magnitude; Eq. 17 passes a "
              "force toward the fixture only from this on (eight counts of the Mini45; `controller/README.md`)");
    b->Number("torque_Nm", &c->deadband.torque_Nm, 0, 5, "N m", "the same for the torque (nineteen counts)");
  });
  a->Child("thresholds", "", [&](Archive* t) { Serialize(t, &c->thresholds); });
  a->Child("limits", "", [&](Archive* l) {
    l->Number("linear_mps", &c->limits.linear_mps, 1e-4, 5, "m/s",
              "the hand's part of the twist is limited first, Eq. 18's correction kept (`controller/README.md`)");
    l->Number("angular_radps", &c->limits.angular_radps, 1e-4, 10, "rad/s", "the same for the angular velocity");
  });
}

void Serialize(Archive* a, SensorConfig* c) {
  a->Number("force_noise_N", &c->force_noise_N, 0, 100, "N", "white noise σ per axis (ATI Mini45: one count)");
  a->Number("torque_noise_Nm", &c->torque_noise_Nm, 0, 10, "N m", "white noise σ per axis");
  a->Number("force_offset_N", &c->force_offset_N, 0, 100, "N", "zero offset, uniform ± per axis; the tare removes it");
  a->Number("torque_offset_Nm", &c->torque_offset_Nm, 0, 10, "N m", "zero offset, uniform ± per axis");
  a->Number("force_resolution_N", &c->force_resolution_N, 0, 10, "N", "quantisation (SI-290-10)");
  a->Number("torque_resolution_Nm", &c->torque_resolution_Nm, 0, 1, "N m", "quantisation (SI-290-10)");
  a->Number("force_range_N", &c->force_range_N, 1, 1e5, "N", "beyond: an overload fault");
  a->Number("torque_range_Nm", &c->torque_range_Nm, 0.1, 1e4, "N m", "beyond: an overload fault");
  a->Number("tare_s", &c->tare_s, 0, 10, "s", "bias averaged with the arm still, before t = 0");
  a->Bool("mean_over_tick", &c->mean_over_tick,
          "the tick's wrench is the mean of the physics-rate samples since the last tick (Sec. 2's \"mean value "
          "calculation\"); false: the sample of the tick's step (the sensor is then read only at the ticks)");
  a->Number("lowpass_hz", &c->lowpass_hz, 0, 100, "Hz (0: off)",
            "Butterworth low-pass at the controller's rate on the tick's wrench (Sec. 2's \"filtering\"); 0 off");
  long order = c->lowpass_order;
  a->Integer("lowpass_order", &order, 1, 2, "", "the low-pass's order: 1 or 2");
  c->lowpass_order = static_cast<int>(order);
  a->Bool("gravity_compensation", &c->gravity_compensation, "subtract the tool's weight at its orientation");
}

void Serialize(Archive* a, HandEffort* e) {
  a->Number("max_force_N", &e->max_force_N, 1, 200, "N",
            "cap on the hand's own force (impedance, wrist, bias; not a scripted `push`)");
  a->HumanRange("max_force_N", 5, 40, "~15 % of one-handed push/pull strength, sustainable (Rohmert 1960)");
  a->Number("max_torque_Nm", &e->max_torque_Nm, 0.05, 10, "N m", "cap on the hand's own torque");
  a->HumanRange("max_torque_Nm", 0.5, 3, "~15 % of forearm pronation/supination strength (Mital 1988)");
  a->Number("max_lead_mm", &e->max_lead_m, 1, 500, "mm",
            "the intention waits for the tool: the script's clock slows once the intended grip leads the actual one "
            "by half this, and stops at it (strokes and rotations)",
            Conv::kMm);
  a->HumanRange("max_lead_mm", 10, 100, "how far a person's intention runs ahead of a held-back tool (ours)");
  a->Number("max_lead_deg", &e->max_lead_rad, 1, 180, "deg", "the same for the grip's orientation", Conv::kDeg);
  a->HumanRange("max_lead_deg", 5, 45, "likewise for a turn (ours)");
  a->Number("wrist_share", &e->wrist_share, 0, 1, "fraction",
            "share of a turn's moment about its axis made by the wrist as a couple about that axis rather than by "
            "pulling the grip around (a pull that also tips a tilted tool)");
  a->HumanRange("wrist_share", 0.5, 1, "\"the act of rotating rather demands applied moments than forces\" (Sec. 4.2)");
  a->Number("bias_N", &e->bias_N, 0, 50, "N",
            "a steady force on the handle: the part of the forearm's weight resting on it (`sim/README.md`)");
  a->HumanRange("bias_N", 0, 8, "up to half the forearm and hand's weight, 2.2 % of a 75 kg body (Winter's tables)");
  Direction(a, "bias_direction", &e->bias_direction_B, "the bias's direction (default down: the forearm's weight)");
}

void Serialize(Archive* a, HandPerception* p) {
  a->Number("threshold_mm", &p->threshold_m, 0, 1000, "mm",
            "across the scripted motion the hand's intention follows the grip up to this deviation from the "
            "scripted pose and steers back only the excess (0: anchored in space; `sim/README.md`)",
            Conv::kMm);
  a->HumanRange("threshold_mm", 2, 20, "hand localisation SD 0.9-1.0 cm (proprioception; van Beers et al. 1998)");
  a->Number("threshold_deg", &p->threshold_rad, 0, 180, "deg", "the same for the grip's orientation", Conv::kDeg);
  a->HumanRange("threshold_deg", 2, 10, "wrist position sense: 4.6 deg variable, 5.9 deg absolute error (Marini 2016)");
}

// The joints' (or actuators') names, space-separated, into `names`: as many
// as the arm has, at most kMaxJoints.
void JointNames(Archive* a, const char* key, std::vector<std::string>* names, const char* doc) {
  std::string text;
  for (const std::string& n : *names) text += (text.empty() ? "" : " ") + n;
  a->Text(key, &text, doc);
  if (!a->reading()) return;
  std::istringstream in(text);
  std::vector<std::string> got{std::istream_iterator<std::string>(in), std::istream_iterator<std::string>()};
  if (got.empty() || got.size() > static_cast<std::size_t>(kMaxJoints))
    a->Fail(key, std::to_string(got.size()) + " names",
            "1 to " + std::to_string(kMaxJoints) + " names, space-separated, from the base out");
  *names = got;
}

void SerializeRobotNames(Archive* a, RobotNames* n) {
  JointNames(a, "joints", &n->joints,
             "the arm's hinge joints (every degree of freedom of the model), from the base out, space-separated");
  JointNames(a, "actuators", &n->actuators, "their motors, in the same order (each with a ctrlrange: the torque limit)");
  if (a->reading() && n->actuators.size() != n->joints.size())
    a->Fail("actuators", std::to_string(n->actuators.size()) + " names for " + std::to_string(n->joints.size()) +
                             " joints", "one actuator per joint, in the joints' order");
  a->Text("flange_site", &n->flange_site, "the flange: Eq. 9's EE frame");
  a->Text("ft_site", &n->ft_site, "the F/T sensor's frame, a site on sensor_body");
  a->Text("sensor_body", &n->sensor_body, "the body the sensor carries: the handle and its tool");
  a->Text("handle_body", &n->handle_body, "the handle, which includes `tool.xml` (the tool's socket)");
  a->Text("grip_site", &n->grip_site, "where the hand holds the handle");
  a->Text("force_sensor", &n->force_sensor, "a force sensor on ft_site");
  a->Text("torque_sensor", &n->torque_sensor, "a torque sensor on ft_site");
  a->Text("speed_limits", &n->speed_limits, "a custom numeric of the joints' speed limits, one per joint, rad/s");
}

void Serialize(Archive* a, ScenarioFields* s) {
  a->Choice("kind", &s->kind, {"scenario"},
            "what the file is; may be left out (vfsim's other files say theirs: calibration, fit, paper_values, ledger, posterior)");
  a->External("calibration", "a fit's values: `{file, experiment}` (see above)",
              R"({"type": "object", "properties": {"file": {"type": "string"}, "experiment": {"type": "string"}},
                  "required": ["file", "experiment"], "additionalProperties": false})");
  a->Text("name", &s->name, "shown in outputs", "the file stem or the variant's name");
  a->Number("duration_s", &s->duration_s, 0.01, 36000, "s", "the run, after settle and tare");
  a->Integer("seed", &s->seed, 0, 1L << 53, "", "every random draw (sensor, hand, servo)");
  a->Child("robot", "", [&](Archive* r) {
    r->Text("model", &s->model, "MJCF, relative to `models/` (or `$VFSIM_MODELS`), or absolute");
    r->Text("tool", &s->tool, "the tool in the handle's socket: `none`, a name in `models/tools/`, or an `.xml` path");
    PoseFields ee;
    if (r->OptionalChild("ee_tcp", "Eq. 9's EE→TCP transform, if stated", "the tool's `tcp` site",
                         [&](Archive* p) { Serialize(p, &ee); }))
      s->ee_tcp = ee;
    r->OptionalChild("names", "what the model's elements are called, for an arm of your own (models/README.md)",
                     "models/pa10.xml's", [&](Archive* n) { SerializeRobotNames(n, &s->robot_names); });
  });
  a->Child("target", "T_TAR, the fixture's centre (Sec. 5.1); must be reachable", [&](Archive* p) {
    Serialize(p, &s->target);
    TargetMotion m = s->loop.target_motion;
    if (p->OptionalChild("motion", "the target moves (a patient breathing) and a navigation system measures it",
                         "still", [&](Archive* c) {
                           Serialize(c, &m);
                           SerializeTrack(c, &s->track_csv);
                         }))
      s->loop.target_motion = m;
  });
  a->Child("start", "", [&](Archive* st) {
    // One per joint: the count robot.names.joints gives (the PA10's six by default).
    const int joints = static_cast<int>(s->robot_names.joints.size());
    st->JointNumbers("ik_seed_deg", joints, &s->ik_seed_rad, -360, 360, "deg",
                     "IK starts here and stays on its branch; an arm of other than six joints gives its own", "",
                     Conv::kDeg);
    Eigen::VectorXd q;
    if (st->JointNumbers("joints_deg", joints, &q, -360, 360, "deg",
                         "the start as joint angles, base out, instead (within the joint limits)", "", Conv::kDeg)) {
      if (st->Has("tcp")) st->Fail("tcp", "give the start as joints_deg or as tcp, not both", "one of them");
      s->joints_rad = q;
    }
    PoseFields tcp = ScenarioFields::PaperTarget();  // each field's default, as the target's
    if (!s->joints_rad && st->OptionalChild("tcp", "the TCP's start, solved by IK; must be reachable", "the target",
                                            [&](Archive* p) { Serialize(p, &tcp); }))
      s->start_tcp = tcp;
  });
  a->Child("fixture", "", [&](Archive* f) {
    f->List("units", "the virtual units: at most 3 of each kind, independent", [&](Archive* e, int index) {
      VirtualUnit u;
      Serialize(e, &u, index);
      if (index >= 0) s->units.push_back(u);
    });
    PathSpec path;
    if (f->OptionalChild("path", "a path fixture (Bettini's): guidance along a polyline or curve, the error the "
                         "distance to its closest point; units beside it may only be angular",
                         "none: the units alone", [&](Archive* p) { Serialize(p, &path); }))
      s->path = path;
    SurfaceSpec surface;
    if (f->OptionalChild("surface", "a surface fixture: guidance over a closed mesh's surface at an offset, its "
                         "tangent plane the two linear units, the error the distance to its closest point along the "
                         "normal; units beside it may only be angular",
                         "none", [&](Archive* p) { Serialize(p, &surface); })) {
      if (s->path) f->Fail("surface", "given beside a path", "one of path and surface");
      s->surface = surface;
    }
    f->List("boundaries", "boundary fixtures: regions to keep out of or in, the admittance toward each falling to "
            "zero at it", [&](Archive* e, int index) {
              BoundarySpec b;
              Serialize(e, &b);
              if (index >= 0) s->boundaries.push_back(b);
            });
    EnumField(f, "error_angle", &s->error_angle, kErrorAngleNames,
              "Eq. 13: |e_r| is the rotation's whole angle, or half of it as the paper writes the quaternion "
              "[cos phi, e' sin phi] (measured and compensated alike; `controller/deviation_error.h`)");
    EnumField(f, "orientation_error", &s->orientation_error, kOrientationErrorNames,
              "Eq. 11-14's orientation error where rotation about an axis is allowed: `nearest`, the rotation to the "
              "nearest allowed orientation (a turn about the axis is no error anywhere), or `projected`, the paper as "
              "written: the rotation vector of R_TAR^T R_TCP projected by P_V as the fixture stands at the target, "
              "through which a turn leaks into e_V (measured and compensated alike; `controller/deviation_error.h`)");
    f->Child("bound", "", [&](Archive* b) {
      b->Number("pos_mm", &s->loop.bound_pos_m, 1e-3, 10000, "mm",
                "a tick whose |e_Vp| passes this is a fixture violation: counted in `safety.fixture_violation`, "
                "named on the summary line",
                Conv::kMm);
      b->Number("ori_deg", &s->loop.bound_ori_rad, 1e-3, 180, "deg", "the same for |e_Vr|", Conv::kDeg);
    });
    f->Bool("stop_on_violation", &s->loop.stop_on_violation, "true: a violation is a fault that stops the run (exit 3)");
  });
  a->Child("control", "", [&](Archive* c) { SerializeControl(c, s); });
  a->Child("hand", "", [&](Archive* h) {
    h->Bool("enabled", &s->hand_enabled, "false: nobody holds the handle (the hand's fields are still checked)");
    h->OptionalChild("replay", "a recorded hand instead of the script: `vfsim live --record`'s input.csv, "
                     "replayed step by step (README, \"Be the hand\")", "the script", [&](Archive* r) {
      r->Text("file", &s->hand_replay_csv,
              "input.csv (tools/scenario/input_csv.h), relative to the scenario file; the wrench it holds acts on "
              "the handle at each physics step, zero after its end");
      if (r->reading() && s->hand_replay_csv.empty()) r->Fail("file", "missing", "a path to an input.csv");
    });
    Serialize(h, &s->hand, &s->pivot_given);
  });
  a->Child("tissue", "what the tool can touch: the scene's tissue geoms and their contact (sim/README.md, "
           "\"Tissue\")", [&](Archive* t) {
    EnumField(t, "law_sees", &s->loop.tissue_seen, kTissueSeenNames,
              "while touching: the law is given the sensor's reading, the hand and the tissue summed (a real "
              "robot's), or hand_only, the true contact wrench taken out (an oracle no sensor is)");
    t->List("geoms", "the scene's geoms the tool touches as tissue, each contact a spring and damper at rest",
            [&](Archive* e, int index) {
              TissueSpec g;
              e->Text("geom", &g.geom, "the model's geom, collidable with the tool's (contype/conaffinity)");
              e->Required("geom", "a geom name of the model");
              e->Number("stiffness_N_per_m", &g.stiffness_N_per_m, 1, 1e7, "N/m",
                        "the contact's spring: from a published modulus for the tool's tip (the example's: "
                        "scenarios/examples/anatomy/README.md)");
              e->Number("damping_Ns_per_m", &g.damping_Ns_per_m, 0, 1e5, "N s/m", "the contact's damper");
              if (index >= 0) s->tissue.push_back(g);
            });
  });
  a->Child("sensor", "", [&](Archive* c) { Serialize(c, &s->loop.sensor); });
  a->Child("servo", "", [&](Archive* c) { Serialize(c, &s->loop.servo); });
  a->Child("loop", "", [&](Archive* l) {
    LoopConfig& c = s->loop;
    l->Number("control_rate_hz", &c.control_rate_hz, 1, 1538, "Hz",
              "the admittance controller; a whole number of Hz up to the physics rate");
    l->Number("settle_s", &c.settle_s, 0, 10, "s", "the arm settles before the tare");
    l->Number("stop_after_script_s", &c.stop_after_script_s, -1, 36000, "s (-1: never)",
              "the run ends this long after the hand's script finished (a hand that waits for the tool makes its "
              "whole motion), `duration_s` then the longest it may last; -1: the run lasts `duration_s`");
    l->Number("fault_stop_s", &c.fault_stop_s, 0, 10, "s",
              "after a fault, the servo holds zero velocity this long with the hand let go (not logged as ticks; "
              "`fault.stop` in the summary says how the arm stopped)");
    long delay = c.command_delay_steps;
    l->Integer("command_delay_steps", &delay, 0, 1538, "physics steps",
               "the controller's command reaches the servo this many 1538 Hz steps after its tick (transport: the "
               "LabVIEW-RT cycle and the PA10's bus; `sim/README.md`)");
    c.command_delay_steps = static_cast<int>(delay);
    {
      const int joints = static_cast<int>(s->robot_names.joints.size());
      Eigen::VectorXd sd;
      if (l->JointNumbers("joint_noise_deg", joints, &sd, 0, 10, "deg",
                          "the joint angles the controller reads are off the arm's by white noise of this standard "
                          "deviation per joint, drawn at every tick; the TCP pose the law, the command's frame and the "
                          "errors read is their forward kinematics (the paper's tables are its controller's own, "
                          "Eq. 19). No documented source sets it for the PA10 (`scenarios/paper/DISCUSSION.md` "
                          "weighs what the paper's compensated rows imply)",
                          "exact", Conv::kDeg))
        c.joint_noise_rad = sd;
    }
    l->Number("null_space_gain_per_s", &c.dls.null_space_gain_per_s, 0, 100, "1/s",
              "an arm of more than six joints: its self-motion pulls each joint toward the middle of its range at "
              "this rate, in the Jacobian's null space (the TCP's twist unchanged; no effect on six joints; "
              "`models/README.md`)");
    l->Child("ring", "whether the loop rang: the commanded twist's RMS above `cutoff_hz` against a limit per "
             "block; recorded in `safety.ringing` and named on the summary line, not a fault", [&](Archive* r) {
      r->Number("cutoff_hz", &c.ring.cutoff_hz, 1, 500, "Hz",
                "above voluntary motion (< 10 Hz) and physiological tremor (8-12 Hz); 4th-order Butterworth high-pass");
      r->Number("linear_mps", &c.ring.linear_mps, 1e-6, 10, "m/s",
                "the loop rang if the commanded linear velocity's RMS above the cut-off passes this (2 % of the "
                "default twist limit)");
      r->Number("angular_radps", &c.ring.angular_radps, 1e-6, 100, "rad/s", "the same for the angular velocity");
      r->Number("window_s", &c.ring.window_s, 0.01, 3600, "s",
                "the RMS is taken per window of this length; the loop rang if it passed a limit in more than half "
                "of them (sustained, not a step's transient)");
      r->Number("chatter_share", &c.ring.chatter_share, 0.01, 100, "",
                "a window chatters when a block's RMS above the cut-off passes its limit and this share of the "
                "block's commanded RMS in the window (a brief buzz); recorded in `safety.ringing.chatter` and "
                "the run's `flags`, named on the summary line, not a fault");
    });
  });
  a->Child("record", "", [&](Archive* r) {
    r->Bool("ticks", &s->record_ticks, "write the ticks, one row per 200 Hz tick (`vfsim schema --ticks`)");
    r->Choice("format", &s->record_format, {"csv", "npy"},
              "`csv`: ticks.csv, each number the shortest text that reads back as the same double; `npy`: "
              "ticks.npy, NumPy's .npy of float64 rows (mode as 0 none, 1 manual, 2 autonomous; `np.load` reads it), "
              "the column names in ticks.npy.json; the same numbers, 2.3x smaller, read about 100x faster (README, Benchmarks)");
  });
  a->Child("faults", "", [&](Archive* f) { Serialize(f, &s->loop.inject); });
}

FieldDoc ScenarioSchema() {
  FieldDoc root;
  root.kind = FieldDoc::Kind::kMap;
  ScenarioFields defaults;
  DocArchive a(&root);
  Serialize(&a, &defaults);
  return root;
}

}  // namespace vfsim

// ticks.csv's columns.
#include "tools/experiment/tick_columns.h"

#include <cctype>
#include <sstream>

#include "controller/units.h"

namespace vfsim {

namespace {

void Put(double** out, const Vec3& v) {
  for (int i = 0; i < 3; ++i) *(*out)++ = v[i];
}
void Put(double** out, const Quat& q) {
  for (double c : {q.w(), q.x(), q.y(), q.z()}) *(*out)++ = c;
}
// A C-frame 6-vector, as the columns give it: in the base frame.
void PutC(double** out, const TickRecord& r, const Vec6& v_C) {
  const Vec6 v_B = Rotate6(r.tcp_B.q_B.toRotationMatrix(), v_C);
  Put(out, Vec3(v_B.head<3>()));
  Put(out, Vec3(v_B.tail<3>()));
}

std::vector<std::string> Named(const std::string& prefix, const std::vector<std::string>& parts) {
  std::vector<std::string> v;
  for (const std::string& p : parts) v.push_back(prefix + p);
  return v;
}
const std::vector<std::string> kXyz = {"x", "y", "z"}, kWxyz = {"w", "x", "y", "z"};

}  // namespace

const std::vector<TickColumnGroup>& TickColumnGroups() {
  static const std::vector<TickColumnGroup> groups = {
      {{"t"}, "t", "s", "run time of the tick", [](const TickRecord& r, double* o) { *o = r.t_s; }},
      {{"mode"}, "mode", "", "the law that ran: `none`, `manual` or `autonomous` (`combined` shows which)",
       [](const TickRecord& r, double* o) { *o = static_cast<double>(r.control.law); }},
      {Named("p_tcp_", kXyz), "p_tcp_*", "m", "TCP position",
       [](const TickRecord& r, double* o) { Put(&o, r.tcp_B.p_B); }},
      {Named("q_tcp_", kWxyz), "q_tcp_*", "", "TCP orientation, a quaternion w, x, y, z",
       [](const TickRecord& r, double* o) { Put(&o, r.tcp_B.q_B); }},
      {Named("p_tar_", kXyz), "p_tar_*", "m", "target position (as the controller saw it)",
       [](const TickRecord& r, double* o) { Put(&o, r.target_B.p_B); }},
      {Named("q_tar_", kWxyz), "q_tar_*", "", "target orientation",
       [](const TickRecord& r, double* o) { Put(&o, r.target_B.q_B); }},
      {{"gamma_fx", "gamma_fy", "gamma_fz", "gamma_tx", "gamma_ty", "gamma_tz"}, "gamma_f*, gamma_t*", "N, N·m",
       "the wrench fed to the law, at the TCP, before Eq. 17",
       [](const TickRecord& r, double* o) { PutC(&o, r, r.control.gamma_C); }},
      {{"ev_px", "ev_py", "ev_pz", "ev_rx", "ev_ry", "ev_rz"}, "ev_p*, ev_r*", "m, rad", "e_V, Eq. 14, as the simulator measures it (whatever the law reports)",
       [](const TickRecord& r, double* o) { PutC(&o, r, r.error.e_V_C); }},
      {{"xd_vx", "xd_vy", "xd_vz", "xd_wx", "xd_wy", "xd_wz"}, "xd_v*, xd_w*", "m/s, rad/s",
       "the law's twist before saturation", [](const TickRecord& r, double* o) { PutC(&o, r, r.control.twist_law_C); }},
      {{"err_pos_mm", "err_ori_deg"}, "err_pos_mm, err_ori_deg", "mm, deg", "Eq. 19, measured",
       [](const TickRecord& r, double* o) {
         o[0] = r.error.pos_m * 1e3;
         o[1] = RadToDeg(r.error.ori_rad);
       }},
      {{"xc_vx", "xc_vy", "xc_vz", "xc_wx", "xc_wy", "xc_wz"}, "xc_v*, xc_w*", "m/s, rad/s",
       "the commanded twist, after saturation and the safety net", [](const TickRecord& r, double* o) {
         Put(&o, Vec3(r.twist_cmd_B.head<3>()));
         Put(&o, Vec3(r.twist_cmd_B.tail<3>()));
       }},
      {{"saturated"}, "saturated", "0 or 1", "whether the twist limits scaled it (the law's, or the safety net's)",
       [](const TickRecord& r, double* o) { *o = r.control.saturated || r.net_limited ? 1 : 0; }},
      {{}, "q_<joint>", "rad", "joint positions, one per joint, base out (`q_s1` … `q_w2` on the PA10)",
       [](const TickRecord& r, double* o) {
         for (int j = 0; j < r.q.size(); ++j) o[j] = r.q[j];
       }},
      {{"hand_fx", "hand_fy", "hand_fz", "hand_tx", "hand_ty", "hand_tz"}, "hand_f*, hand_t*", "N, N·m",
       "the hand's wrench at the grip", [](const TickRecord& r, double* o) {
         Put(&o, Vec3(r.hand_wrench_B.head<3>()));
         Put(&o, Vec3(r.hand_wrench_B.tail<3>()));
       }},
      {Named("hand_p_", kXyz), "hand_p_*", "m", "where the hand means the grip to be",
       [](const TickRecord& r, double* o) { Put(&o, r.hand_intended_B.p_B); }},
      {{"tissue_fx", "tissue_fy", "tissue_fz", "tissue_tx", "tissue_ty", "tissue_tz"}, "tissue_f*, tissue_t*",
       "N, N·m", "the tissue's contact wrench on the tool, the torque about the TCP (0: no tissue touched); the "
       "sensor reads it and the hand's together", [](const TickRecord& r, double* o) {
         Put(&o, Vec3(r.tissue_wrench_B.head<3>()));
         Put(&o, Vec3(r.tissue_wrench_B.tail<3>()));
       }},
      {{"tissue_depth_mm"}, "tissue_depth_mm", "mm", "the tool's deepest contact into tissue",
       [](const TickRecord& r, double* o) { *o = r.tissue_depth_m * 1e3; }},
  };
  return groups;
}

TickLayout::TickLayout(const std::vector<std::string>& joints) : joints_(static_cast<int>(joints.size())) {
  for (const TickColumnGroup& g : TickColumnGroups()) {
    if (!g.names.empty()) {
      names_.insert(names_.end(), g.names.begin(), g.names.end());
      continue;
    }
    for (const std::string& joint : joints) {
      std::string name = "q_" + joint;
      for (char& c : name)  // a CSV name: letters, digits and _
        c = std::isalnum(static_cast<unsigned char>(c)) ? static_cast<char>(std::tolower(static_cast<unsigned char>(c))) : '_';
      names_.push_back(name);
    }
  }
  for (const std::string& n : names_) header_ += (header_.empty() ? "" : ",") + n;
  header_ += "\n";
}

void TickLayout::Values(const TickRecord& r, double* out) const {
  for (const TickColumnGroup& g : TickColumnGroups()) {
    g.values(r, out);
    out += g.names.empty() ? joints_ : static_cast<int>(g.names.size());
  }
}

std::string TickColumnsMarkdown() {
  std::ostringstream md;
  md << "| columns | unit | meaning |\n|---|---|---|\n";
  for (const TickColumnGroup& g : TickColumnGroups()) {
    std::string shown;
    std::stringstream parts(g.shown);
    for (std::string p; std::getline(parts, p, ',');) {
      const std::size_t b = p.find_first_not_of(' ');
      shown += (shown.empty() ? "" : ", ") + std::string("`") + p.substr(b) + "`";
    }
    md << "| " << shown << " | " << g.unit << " | " << g.meaning << " |\n";
  }
  return md.str();
}

}  // namespace vfsim

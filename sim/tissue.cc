// The tissue's contact wrench on the tool, from MuJoCo's contact forces.
#include "sim/tissue.h"

#include <algorithm>

namespace vfsim {

TissueContact TissueContactNow(const mjModel* m, const mjData* d, const std::vector<int>& tissue_geoms,
                               const Vec3& about_B) {
  TissueContact out;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const bool first = std::find(tissue_geoms.begin(), tissue_geoms.end(), c.geom1) != tissue_geoms.end();
    const bool second = std::find(tissue_geoms.begin(), tissue_geoms.end(), c.geom2) != tissue_geoms.end();
    if (first == second) continue;  // not tissue and tool (or tissue on tissue)
    mjtNum f6[6];
    mj_contactForce(m, d, i, f6);  // in the contact frame: the force on geom2, from geom1 along the normal
    Vec3 f_B = Vec3::Zero();
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) f_B[k] += c.frame[3 * r + k] * f6[r];
    if (second) f_B = -f_B;  // the tool is geom1: the force on it is the opposite
    const Vec3 at(c.pos[0], c.pos[1], c.pos[2]);
    out.wrench_B.head<3>() += f_B;
    out.wrench_B.tail<3>() += (at - about_B).cross(f_B);
    out.depth_m = std::max(out.depth_m, -c.dist);
    ++out.contacts;
  }
  return out;
}

}  // namespace vfsim

// Mesh regions against the shapes the meshes were made from
// (tools/anatomy_meshes.py, placed by models/anatomy/*.xml): at many points
// inside and outside, the mesh's signed distance is within its tessellation's
// error of the shape's analytic one, and its sign is the shape's.
#include "sim/mesh_region.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <random>

#include "tests/sim/sim_test_support.h"
#include "tests/sim/uv_sphere.h"

namespace vfsim {
namespace {

const std::string kOrgans = testing::SourceTree() + "/models/anatomy/organs.xml";
const std::string kSpine = testing::SourceTree() + "/models/anatomy/spine.xml";

// The scene's model, loaded as RobotModel loads one (the tool staged).
const RobotModel& Scene(const std::string& path, const char* tool) {
  static std::map<std::string, std::unique_ptr<RobotModel>> cache;
  auto& m = cache[path];
  if (!m) m = std::make_unique<RobotModel>(path, testing::ToolPath(tool));
  return *m;
}

// Where a geom is, as the scene file writes it.
struct Place {
  Vec3 p;
  Mat3 R;
};

// Signed distance to the ellipsoid x^2/a^2 + y^2/b^2 + z^2/c^2 = 1, positive
// inside (Eberly, "Distance from a point to an ellipse, an ellipsoid, or a
// hyperellipsoid", 2013: the root of F(t) = sum (a_i y_i / (t + a_i^2))^2 - 1
// by bisection, the point in the first octant).
double EllipsoidSdf(const Vec3& semi, const Vec3& p) {
  const Vec3 y = p.cwiseAbs();
  const auto F = [&](double t) {
    double s = 0;
    for (int i = 0; i < 3; ++i) s += std::pow(semi[i] * y[i] / (t + semi[i] * semi[i]), 2);
    return s - 1;
  };
  const double lo0 = -semi.minCoeff() * semi.minCoeff() + 1e-15;
  double lo = lo0, hi = y.norm() * semi.maxCoeff() + 1;
  for (int k = 0; k < 200; ++k) {
    const double mid = (lo + hi) / 2;
    (F(mid) > 0 ? lo : hi) = mid;
  }
  const double t = (lo + hi) / 2;
  Vec3 x;
  for (int i = 0; i < 3; ++i) x[i] = semi[i] * semi[i] * y[i] / (t + semi[i] * semi[i]);
  const double d = (y - x).norm();
  return (y.cwiseQuotient(semi).squaredNorm() < 1) ? d : -d;
}

double BoxSdf(const Vec3& half, const Vec3& p) {
  const Vec3 q = p.cwiseAbs() - half;
  return -(q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0));
}

double CylinderSdf(double r, double half_length, const Vec3& p) {  // about z
  const double dr = p.head<2>().norm() - r, dz = std::abs(p.z()) - half_length;
  return -(std::hypot(std::max(dr, 0.0), std::max(dz, 0.0)) + std::min(std::max(dr, dz), 0.0));
}

// The mesh's Hausdorff distance from a convex shape its vertices lie on:
// the farthest any point of a triangle is inside the shape. Sampled on a
// grid of `n` steps per edge (`sampled`); the shape's distance changes by at
// most the step between samples (it is 1-Lipschitz), which `bound` adds.
struct Tessellation {
  double sampled = 0, bound = 0;
};
template <class Sdf>
Tessellation TessellationError(const std::vector<Vec3>& v, const std::vector<std::array<int, 3>>& f, Sdf sdf,
                               int n) {
  double worst = 0, step = 0;
  for (const auto& t : f) {
    step = std::max({step, (v[t[1]] - v[t[0]]).norm() / n, (v[t[2]] - v[t[1]]).norm() / n,
                     (v[t[0]] - v[t[2]]).norm() / n});
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const Vec3 x = v[t[0]] + (v[t[1]] - v[t[0]]) * (double(i) / n) + (v[t[2]] - v[t[0]]) * (double(j) / n);
        worst = std::max(worst, std::abs(sdf(x)));
      }
  }
  return {worst, worst + step};
}

// The mesh of geom `name` in the geom's own frame (the analytic shape's).
struct GeomMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> faces;
  std::shared_ptr<const MeshRegion> in_base;
  Place place;
};

GeomMesh MeshOf(const RobotModel& robot, const std::string& name) {
  const mjModel* m = robot.m();
  GeomMesh out;
  out.in_base = MeshRegion::FromGeom(m, name);
  const int g = mj_name2id(m, mjOBJ_GEOM, name.c_str());
  DataPtr d = robot.MakeData();
  mj_kinematics(m, d.get());
  for (int r = 0; r < 3; ++r) {
    out.place.p[r] = d->geom_xpos[3 * g + r];
    for (int c = 0; c < 3; ++c) out.place.R(r, c) = d->geom_xmat[9 * g + 3 * r + c];
  }
  const int mesh = m->geom_dataid[g];
  for (int i = 0; i < m->mesh_vertnum[mesh]; ++i) {
    const float* p = m->mesh_vert + 3 * (m->mesh_vertadr[mesh] + i);
    out.vertices.push_back(Vec3(p[0], p[1], p[2]));
  }
  for (int i = 0; i < m->mesh_facenum[mesh]; ++i) {
    const int* t = m->mesh_face + 3 * (m->mesh_faceadr[mesh] + i);
    out.faces.push_back({t[0], t[1], t[2]});
  }
  return out;
}

// At 2000 points about the shape (from deep inside to 3 sizes out), in the
// base frame: the mesh's distance within `tolerance` of the shape's, the
// sign the shape's wherever the shape's is beyond the tolerance, the
// gradient a unit vector, and the closest point on the surface.
template <class Sdf>
void ExpectNearShape(const GeomMesh& g, Sdf sdf, const Vec3& half, double tolerance) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  int inside = 0, outside = 0;
  for (int k = 0; k < 2000; ++k) {
    // Odd: within the shape's box (mostly inside); even: up to 3 sizes out.
    const Vec3 scale = k % 2 ? Vec3(0.9 * half) : Vec3::Constant(3 * half.maxCoeff());
    const Vec3 local(u(rng) * scale.x(), u(rng) * scale.y(), u(rng) * scale.z());
    const Vec3 p_B = g.place.R * local + g.place.p;
    Vec3 n;
    const double d_mesh = g.in_base->SignedDistance(p_B, &n);
    const double d_true = sdf(local);
    ASSERT_NEAR(d_mesh, d_true, tolerance) << "at " << local.transpose();
    if (std::abs(d_true) > tolerance) {
      ASSERT_EQ(d_mesh > 0, d_true > 0) << "at " << local.transpose();
    }
    ASSERT_NEAR(n.norm(), 1, 1e-9);
    // A step along the gradient raises the distance by about the step.
    const double h = 1e-7;  // short of the medial axis but for a rare point
    Vec3 unused;
    EXPECT_NEAR(g.in_base->SignedDistance(p_B + h * n, &unused) - d_mesh, h, 0.2 * h) << "at " << local.transpose();
    const Vec3 c = g.in_base->Closest(p_B);
    EXPECT_NEAR(g.in_base->SignedDistance(c, &unused), 0, 1e-9);
    EXPECT_NEAR((c - p_B).norm(), std::abs(d_mesh), 1e-9);
    (d_true > 0 ? inside : outside)++;
  }
  EXPECT_GT(inside, 200);  // both sides were tried
  EXPECT_GT(outside, 200);
}

TEST(MeshRegion, ASphereMeshIsWithinItsTessellationOfTheSphere) {
  const GeomMesh g = MeshOf(Scene(kOrgans, "pointer"), "organ_sphere");
  const auto sdf = [](const Vec3& p) { return 0.030 - p.norm(); };
  const Tessellation error = TessellationError(g.vertices, g.faces, sdf, 12);
  // A 24 x 48 sphere of 30 mm: a 7.5 x 7.5 deg cell's sagitta is ~0.13 mm.
  EXPECT_LT(error.sampled, 0.25e-3);
  ExpectNearShape(g, sdf, Vec3::Constant(0.030), error.bound);
}

TEST(MeshRegion, AnEllipsoidMeshIsWithinItsTessellationOfTheEllipsoid) {
  const GeomMesh g = MeshOf(Scene(kOrgans, "pointer"), "organ_ellipsoid");
  const Vec3 semi(0.040, 0.025, 0.015);
  const auto sdf = [&](const Vec3& p) { return EllipsoidSdf(semi, p); };
  const Tessellation error = TessellationError(g.vertices, g.faces, sdf, 12);
  EXPECT_LT(error.sampled, 0.25e-3);  // the sphere's cells, stretched to 40 mm at most
  ExpectNearShape(g, sdf, semi, error.bound);
}

TEST(MeshRegion, TheBoneBlockAndTheCanalAreTheirBoxAndCylinder) {
  const RobotModel& spine = Scene(kSpine, "drill");
  const GeomMesh block = MeshOf(spine, "bone_block");
  // A box's mesh is the box: exact but for rounding.
  ExpectNearShape(block, [](const Vec3& p) { return BoxSdf(Vec3(0.030, 0.020, 0.020), p); },
                  Vec3(0.030, 0.020, 0.020), 1e-7);
  const GeomMesh canal = MeshOf(spine, "canal");
  const auto sdf = [](const Vec3& p) { return CylinderSdf(0.006, 0.030, p); };
  const double error = 0.006 * (1 - std::cos(kPi / 48)) + 1e-7;  // a 48-gon inscribed in the circle
  ExpectNearShape(canal, sdf, Vec3(0.006, 0.006, 0.030), error);
  // Placed as spine.xml says: the axis along base x at y = -12, z = 280 mm.
  Vec3 n;
  EXPECT_NEAR(canal.in_base->SignedDistance(Vec3(0.5, 0, 0.28), &n), -0.006, error);
  EXPECT_LT((n - Vec3(0, -1, 0)).norm(), 1e-3);  // into the canal: toward -y
  EXPECT_NEAR(canal.in_base->SignedDistance(Vec3(0.52, -0.012, 0.28), &n), 0.006, error);
}

// The distance from p to triangle (a, b, c), written apart from the region's
// own: the plane's if p projects inside, else the nearest edge's.
double TriangleDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const auto segment = [&](const Vec3& u, const Vec3& v) {
    const double t = std::clamp((p - u).dot(v - u) / (v - u).squaredNorm(), 0.0, 1.0);
    return (p - (u + t * (v - u))).norm();
  };
  const Vec3 n = (b - a).cross(c - a).normalized();
  const Vec3 q = p - (p - a).dot(n) * n;
  const bool in = (b - a).cross(q - a).dot(n) >= 0 && (c - b).cross(q - b).dot(n) >= 0 &&
                  (a - c).cross(q - c).dot(n) >= 0;
  if (in) return std::abs((p - a).dot(n));
  return std::min({segment(a, b), segment(b, c), segment(c, a)});
}

// The walk over FCL's hierarchy is exact: on a bumpy closed surface of 20 k
// triangles (not convex, so the nearest triangle is often far down another
// branch than the last one), at points along a path near it and at points
// anywhere, its distance is every triangle's least, tried one by one, and
// its signed distance and gradient are FCL's own query's.
TEST(MeshRegion, TheWalkFindsTheNearestTriangleAsFclAndEveryTriangleDo) {
  const int stacks = 70, slices = 140;
  const testing::TriangleMesh bumpy = testing::UvSphere(
      stacks, slices, [](double th, double ph) { return 0.03 * (1 + 0.3 * std::sin(5 * th) * std::cos(4 * ph)); });
  const std::vector<Vec3>& v = bumpy.vertices;
  const std::vector<std::array<int, 3>>& f = bumpy.faces;
  const MeshRegion mesh(v, f, "bumpy");
  ASSERT_EQ(mesh.triangles(), 2 * slices * (stacks - 1));
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  Vec3 p(0.035, 0, 0);
  int inside = 0;
  for (int k = 0; k < 600; ++k) {
    if (k % 2) p = 0.05 * Vec3(u(rng), u(rng), u(rng));                      // anywhere
    else p = 0.033 * Vec3(u(rng), u(rng), u(rng)).normalized() + 0.002 * Vec3(u(rng), u(rng), u(rng));
    double least = 1e9;
    for (const auto& t : f) least = std::min(least, TriangleDistance(p, v[t[0]], v[t[1]], v[t[2]]));
    Vec3 n, n_fcl;
    const double g = mesh.SignedDistance(p, &n), g_fcl = mesh.SignedDistanceFcl(p, &n_fcl);
    EXPECT_NEAR(std::abs(g), least, 1e-12) << "at " << p.transpose();
    EXPECT_NEAR(g, g_fcl, 1e-12) << "at " << p.transpose();
    EXPECT_LT((n - n_fcl).norm(), 1e-9) << "at " << p.transpose();
    inside += g > 0;
  }
  // Both sides were asked about.
  EXPECT_GT(inside, 100);
  EXPECT_LT(inside, 500);
}

// A mesh the sign cannot be read from is refused at load, by name.
TEST(MeshRegion, AnOpenOrInsideOutMeshIsRefused) {
  const std::vector<Vec3> v{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const std::vector<std::array<int, 3>> tet{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  EXPECT_NO_THROW(MeshRegion(v, tet, "tet"));
  Vec3 n;
  EXPECT_GT(MeshRegion(v, tet, "tet").SignedDistance(Vec3(0.1, 0.1, 0.1), &n), 0);
  const std::vector<std::array<int, 3>> open{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}};
  try {
    MeshRegion(v, open, "geom 'x'");
    ADD_FAILURE() << "an open mesh was taken";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("geom 'x': the mesh is not closed"), std::string::npos) << e.what();
  }
  std::vector<std::array<int, 3>> flipped;
  for (const auto& t : tet) flipped.push_back({t[0], t[2], t[1]});
  try {
    MeshRegion(v, flipped, "geom 'x'");
    ADD_FAILURE() << "an inside-out mesh was taken";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("inside out"), std::string::npos) << e.what();
  }
  // A geom that is not a mesh, or moves with the arm, has no fixed region.
  EXPECT_THROW(MeshRegion::FromGeom(Scene(kSpine, "drill").m(), "drill_bit"), ModelError);
  EXPECT_THROW(MeshRegion::FromGeom(Scene(kSpine, "drill").m(), "nope"), ModelError);
}

}  // namespace
}  // namespace vfsim

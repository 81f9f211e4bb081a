// Mesh regions: welding, pseudonormals, FCL's hierarchy and the query.
#include "sim/mesh_region.h"

#include <fcl/fcl.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <tuple>
#include <utility>

namespace vfsim {

struct MeshRegion::Fcl {
  std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> mesh;
  fcl::Sphered point{0};
  fcl::DistanceRequestd request;
  // FCL's object-level distance() makes (and frees) a solver per call: one
  // kept here instead, as the geometry-level call allows.
  fcl::detail::GJKSolver_libccd<double> solver;
  // The last query's nearest triangle, a hint: its distance bounds the next
  // query's, so the hierarchy's walk prunes nearly every branch at once. Any
  // triangle is a valid bound, so threads sharing a region race harmlessly.
  mutable std::atomic<int> hint{0};
  // Whether SignedDistance's walk fits its stack: the hierarchy no deeper
  // than kMaxDepth (else FCL's own query answers).
  static constexpr int kMaxDepth = 128;
  bool walk = false;
};

namespace {

// The closest point of triangle (a, b, c) to p, and which feature it lies on:
// 0 the face, 1..3 edge (a b), (b c), (c a), 4..6 vertex a, b, c (Ericson,
// Real-Time Collision Detection, 5.1.5).
Vec3 ClosestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, int* feature) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return *feature = 4, a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return *feature = 5, b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return *feature = 1, Vec3(a + d1 / (d1 - d3) * ab);
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return *feature = 6, c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return *feature = 3, Vec3(a + d2 / (d2 - d6) * ac);
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return *feature = 2, Vec3(b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b));
  const double denom = 1 / (va + vb + vc);
  return *feature = 0, Vec3(a + ab * (vb * denom) + ac * (vc * denom));
}

}  // namespace

MeshRegion::MeshRegion(const std::vector<Vec3>& vertices, const std::vector<std::array<int, 3>>& triangles,
                       const std::string& what)
    : fcl_(std::make_unique<Fcl>()) {
  // Weld: one vertex per point (to a tenth of a micrometre).
  std::map<std::array<long long, 3>, int> at;
  std::vector<int> welded(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const std::array<long long, 3> key{std::llround(vertices[i].x() * 1e7), std::llround(vertices[i].y() * 1e7),
                                       std::llround(vertices[i].z() * 1e7)};
    const auto [it, fresh] = at.emplace(key, static_cast<int>(vertices_.size()));
    if (fresh) vertices_.push_back(vertices[i]);
    welded[i] = it->second;
  }
  const int nv = static_cast<int>(vertices.size());
  for (const std::array<int, 3>& t : triangles) {
    for (int k : t)
      if (k < 0 || k >= nv) throw ModelError(what + ": a triangle names vertex " + std::to_string(k) + " of " +
                                             std::to_string(nv));
    faces_.push_back({welded[t[0]], welded[t[1]], welded[t[2]]});
  }
  if (faces_.empty()) throw ModelError(what + ": the mesh has no triangles");
  // Face normals, and each edge's two faces: a closed mesh has every edge
  // twice, once each way.
  std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> edges;  // (lo, hi) -> (face, edge)
  double volume = 0;
  face_normal_.resize(faces_.size());
  for (std::size_t f = 0; f < faces_.size(); ++f) {
    const auto& t = faces_[f];
    const Vec3 cross = (vertices_[t[1]] - vertices_[t[0]]).cross(vertices_[t[2]] - vertices_[t[0]]);
    if (!(cross.norm() > 1e-18))
      throw ModelError(what + ": triangle " + std::to_string(f) + " is degenerate (no area)");
    face_normal_[f] = cross.normalized();
    volume += vertices_[t[0]].dot(vertices_[t[1]].cross(vertices_[t[2]])) / 6;
    for (int e = 0; e < 3; ++e) {
      const int u = t[e], v = t[(e + 1) % 3];
      edges[{std::min(u, v), std::max(u, v)}].push_back({static_cast<int>(f), e});
    }
  }
  edge_normal_.resize(faces_.size());
  for (const auto& [key, users] : edges) {
    if (users.size() != 2)
      throw ModelError(what + ": the mesh is not closed (an edge has " + std::to_string(users.size()) +
                       " triangles, a closed surface's has 2): a mesh region must be a solid's surface");
    const Vec3 n = (face_normal_[users[0].first] + face_normal_[users[1].first]).normalized();
    for (const auto& [f, e] : users) edge_normal_[f][e] = n;
  }
  if (!(volume > 0)) throw ModelError(what + ": the mesh is inside out (its triangles face inwards)");
  // Vertices: the incident faces' normals, each weighted by its angle there.
  vertex_normal_.assign(vertices_.size(), Vec3::Zero());
  for (std::size_t f = 0; f < faces_.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = vertices_[faces_[f][k]];
      const Vec3 u = (vertices_[faces_[f][(k + 1) % 3]] - p).normalized();
      const Vec3 w = (vertices_[faces_[f][(k + 2) % 3]] - p).normalized();
      vertex_normal_[faces_[f][k]] += std::acos(std::clamp(u.dot(w), -1.0, 1.0)) * face_normal_[f];
    }
  for (Vec3& n : vertex_normal_) n.normalize();
  // The hierarchy, once.
  fcl_->mesh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  fcl_->mesh->beginModel(static_cast<int>(faces_.size()), static_cast<int>(vertices_.size()));
  std::vector<fcl::Vector3d> points(vertices_.begin(), vertices_.end());
  std::vector<fcl::Triangle> tris;
  tris.reserve(faces_.size());
  for (const auto& t : faces_) tris.emplace_back(t[0], t[1], t[2]);
  fcl_->mesh->addSubModel(points, tris);
  fcl_->mesh->endModel();
  fcl_->request.enable_nearest_points = false;
  int depth = 0;
  std::vector<std::pair<int, int>> open{{0, 1}};  // (node, its depth)
  while (!open.empty()) {
    const auto [node, at] = open.back();
    open.pop_back();
    depth = std::max(depth, at);
    const fcl::BVNode<fcl::OBBRSSd>& bv = fcl_->mesh->getBV(node);
    if (!bv.isLeaf()) open.push_back({bv.leftChild(), at + 1}), open.push_back({bv.rightChild(), at + 1});
  }
  fcl_->walk = depth < Fcl::kMaxDepth;
}

MeshRegion::~MeshRegion() = default;

std::shared_ptr<const MeshRegion> MeshRegion::FromGeom(const mjModel* m, const std::string& geom,
                                                       const Transform& T_frame_B) {
  const int g = mj_name2id(m, mjOBJ_GEOM, geom.c_str());
  if (g < 0) throw ModelError("the model has no geom named '" + geom + "'");
  const int mesh = m->geom_dataid[g];
  if (m->geom_type[g] != mjGEOM_MESH || mesh < 0) throw ModelError("geom '" + geom + "' is not a mesh");
  if (m->body_weldid[m->geom_bodyid[g]] != 0)
    throw ModelError("geom '" + geom + "' is on a body that moves: a mesh region's geom must be fixed in the world");
  // Its pose: the bodies' fixed chain from the world (MuJoCo's compiler put
  // the mesh's own frame into geom_pos/geom_quat).
  mjData* d = mj_makeData(m);
  mj_kinematics(m, d);
  Transform T_B_geom;
  for (int r = 0; r < 3; ++r) {
    T_B_geom.p[r] = d->geom_xpos[3 * g + r];
    for (int c = 0; c < 3; ++c) T_B_geom.R(r, c) = d->geom_xmat[9 * g + 3 * r + c];
  }
  mj_deleteData(d);
  const Transform T = T_frame_B * T_B_geom;
  std::vector<Vec3> vertices(m->mesh_vertnum[mesh]);
  const float* v = m->mesh_vert + 3 * m->mesh_vertadr[mesh];
  for (std::size_t i = 0; i < vertices.size(); ++i)
    vertices[i] = T.R * Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]) + T.p;
  std::vector<std::array<int, 3>> faces(m->mesh_facenum[mesh]);
  const int* f = m->mesh_face + 3 * m->mesh_faceadr[mesh];
  for (std::size_t i = 0; i < faces.size(); ++i) faces[i] = {f[3 * i], f[3 * i + 1], f[3 * i + 2]};
  return std::make_shared<const MeshRegion>(vertices, faces, "geom '" + geom + "'");
}

namespace {

// A lower bound on the distance from p to anything inside the rectangle-swept
// sphere: to the rectangle [0, l0] x [0, l1] at To along axis 0 and 1, less
// the radius (FCL's RSS, math/bv/RSS.h).
double LowerBound(const fcl::RSSd& rss, const Vec3& p) {
  const Vec3 q = rss.axis.transpose() * (p - rss.To);
  const double x = q.x() - std::clamp(q.x(), 0.0, rss.l[0]), y = q.y() - std::clamp(q.y(), 0.0, rss.l[1]);
  return std::max(0.0, std::sqrt(x * x + y * y + q.z() * q.z()) - rss.r);
}

}  // namespace

double MeshRegion::Signed(const Vec3& p, int face, Vec3* n) const {
  const auto& t = faces_[face];
  int feature = 0;
  const Vec3 near = ClosestOnTriangle(p, vertices_[t[0]], vertices_[t[1]], vertices_[t[2]], &feature);
  const Vec3& pseudo = feature == 0   ? face_normal_[face]
                       : feature <= 3 ? edge_normal_[face][feature - 1]
                                      : vertex_normal_[t[feature - 4]];
  const Vec3 r = p - near;
  const double dist = r.norm();
  const bool inside = r.dot(pseudo) < 0;
  // The gradient of g (positive inside) points into the region.
  if (dist > 1e-12) *n = inside ? Vec3(r / dist) : Vec3(-r / dist);
  else *n = -pseudo;
  return inside ? dist : -dist;
}

double MeshRegion::SignedDistance(const Vec3& p, Vec3* n) const {
  if (!fcl_->walk) return SignedDistanceFcl(p, n);
  const fcl::BVHModel<fcl::OBBRSSd>& bvh = *fcl_->mesh;
  const auto distance = [&](int face) {
    const auto& t = faces_[face];
    int feature = 0;
    return (p - ClosestOnTriangle(p, vertices_[t[0]], vertices_[t[1]], vertices_[t[2]], &feature)).norm();
  };
  int best = fcl_->hint.load(std::memory_order_relaxed);
  double best_d = distance(best);
  // Depth first, the nearer child first and the farther kept with its bound:
  // the stack holds at most one node per level (Fcl::walk says it fits).
  std::array<std::pair<int, double>, Fcl::kMaxDepth> stack;
  int top = 0;
  int node = 0;
  double bound = LowerBound(bvh.getBV(0).bv.rss, p);
  for (;;) {
    if (bound < best_d) {
      const fcl::BVNode<fcl::OBBRSSd>& bv = bvh.getBV(node);
      if (bv.isLeaf()) {
        const int face = bv.primitiveId();
        const double d = distance(face);
        if (d < best_d) best_d = d, best = face;
      } else {
        const int a = bv.leftChild(), b = bv.rightChild();
        const double da = LowerBound(bvh.getBV(a).bv.rss, p), db = LowerBound(bvh.getBV(b).bv.rss, p);
        const bool a_first = da <= db;
        stack[top++] = a_first ? std::pair{b, db} : std::pair{a, da};
        node = a_first ? a : b;
        bound = a_first ? da : db;
        continue;
      }
    }
    if (top == 0) break;
    std::tie(node, bound) = stack[--top];
  }
  fcl_->hint.store(best, std::memory_order_relaxed);
  return Signed(p, best, n);
}

double MeshRegion::SignedDistanceFcl(const Vec3& p, Vec3* n) const {
  // The hint's distance, a bound the walk must beat (by a hair, so that a
  // triangle as near is not taken for a nearer one).
  int face = fcl_->hint.load(std::memory_order_relaxed);
  const auto& hinted = faces_[face];
  int feature = 0;
  const Vec3 near = ClosestOnTriangle(p, vertices_[hinted[0]], vertices_[hinted[1]], vertices_[hinted[2]], &feature);
  fcl::DistanceResultd result((p - near).norm() * (1 + 1e-12) + 1e-15);
  fcl::Transform3d at = fcl::Transform3d::Identity();
  at.translation() = p;
  fcl::distance(fcl_->mesh.get(), fcl::Transform3d::Identity(), &fcl_->point, at, &fcl_->solver, fcl_->request,
                result);
  if (result.b1 >= 0 && result.b1 != face) {  // the mesh's triangle nearer than the hint's
    face = static_cast<int>(result.b1);
    fcl_->hint.store(face, std::memory_order_relaxed);
  }
  return Signed(p, face, n);
}

Vec3 MeshRegion::Closest(const Vec3& p) const {
  Vec3 n;
  const double g = SignedDistance(p, &n);
  return p - g * n;
}

}  // namespace vfsim

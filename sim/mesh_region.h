// A closed triangle mesh as a boundary's region (controller/boundary.h's
// RegionDistance), from a mesh geom of the MuJoCo model: the vertices are
// MuJoCo's own (mesh_vert, as its compiler read the STL or OBJ), placed where
// the geom is. FCL builds a bounding-volume hierarchy (OBBRSS) once; a query
// walks it for the nearest triangle, nearer child first, a branch pruned when
// the point's distance to its rectangle-swept sphere is no less than the
// nearest triangle's so far (the last query's nearest is the first bound).
// The walk is exact: FCL's own distance() over the same hierarchy
// (SignedDistanceFcl) is its reference in the tests and the baseline of the
// benchmark, and costs ~3 µs more per query in the traversal's set-up and its
// general sphere-against-box tests. FCL gives no sign for a point inside a
// mesh, so the sign is the nearest feature's angle-weighted
// pseudonormal (Baerentzen & Aanaes, IEEE TVCG 11(3), 2005): exact for a
// closed, consistently oriented mesh, which is checked at load.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "controller/boundary.h"
#include "sim/robot_model.h"

namespace vfsim {

class MeshRegion : public RegionDistance {
 public:
  // The mesh's vertices (any frame) and triangles (indices, counter-clockwise
  // seen from outside). Vertices at the same point are welded (an STL's
  // three per triangle). Throws ModelError naming `what` if the mesh is not
  // closed (an edge not shared by exactly two triangles), is inside out or
  // has a degenerate triangle.
  MeshRegion(const std::vector<Vec3>& vertices, const std::vector<std::array<int, 3>>& triangles,
             const std::string& what);
  ~MeshRegion() override;

  // The region of geom `geom` of m, in the frame `T_frame_B` maps base
  // coordinates into (identity: the base frame): the geom must be a mesh on
  // a body welded to the world, so its place is fixed. Throws ModelError.
  static std::shared_ptr<const MeshRegion> FromGeom(const mjModel* m, const std::string& geom,
                                                     const Transform& T_frame_B = {});

  double SignedDistance(const Vec3& p, Vec3* n) const override;
  // The same, the nearest triangle found by FCL's fcl::distance() instead of
  // the walk (the reference).
  double SignedDistanceFcl(const Vec3& p, Vec3* n) const;
  // The nearest point of the surface to p (SignedDistance's, without the sign).
  Vec3 Closest(const Vec3& p) const;
  int triangles() const { return static_cast<int>(faces_.size()); }
  int vertices() const { return static_cast<int>(vertices_.size()); }

 private:
  struct Fcl;  // FCL's types stay out of this header
  // The signed distance from p to triangle `face` (the nearest), its
  // gradient into *n.
  double Signed(const Vec3& p, int face, Vec3* n) const;
  std::vector<Vec3> vertices_;
  std::vector<std::array<int, 3>> faces_;
  std::vector<Vec3> face_normal_, vertex_normal_;
  std::vector<std::array<Vec3, 3>> edge_normal_;  // per face: edge (v0 v1), (v1 v2), (v2 v0)
  std::unique_ptr<Fcl> fcl_;
};

}  // namespace vfsim

// A closed UV sphere about the origin, as triangles facing out: a pole at
// each end, `stacks` bands of `slices` quads between them (triangles at the
// poles), its radius r(theta, phi) in each direction (a constant: a sphere;
// a varying one: a bumpy, non-convex surface). For the mesh region's test
// and its benchmark.
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include "controller/spatial.h"

namespace vfsim::testing {

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> faces;  // counter-clockwise seen from outside
};

template <typename Radius>
TriangleMesh UvSphere(int stacks, int slices, Radius r) {
  const double pi = std::acos(-1.0);
  TriangleMesh m;
  m.vertices = {{0, 0, r(0.0, 0.0)}, {0, 0, -r(pi, 0.0)}};
  for (int i = 1; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const double th = pi * i / stacks, ph = 2 * pi * j / slices, rho = r(th, ph);
      m.vertices.emplace_back(rho * std::sin(th) * std::cos(ph), rho * std::sin(th) * std::sin(ph), rho * std::cos(th));
    }
  const auto at = [&](int i, int j) { return i == 0 ? 0 : i == stacks ? 1 : 2 + (i - 1) * slices + j % slices; };
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const int a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if (i == 0) m.faces.push_back({a, b, c});
      else if (i == stacks - 1) m.faces.push_back({a, b, d});
      else m.faces.push_back({a, b, c}), m.faces.push_back({a, c, d});
    }
  return m;
}

}  // namespace vfsim::testing

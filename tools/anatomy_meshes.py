#!/usr/bin/python3
"""Procedural anatomy for vfsim's tests and examples, as binary STL (and OBJ on request).

No downloads: every mesh is generated here from its analytic shape, so a test can hold
the mesh's distances to the shape's own (tests/sim/mesh_region_test.cc):

  bone_block.stl   a 60 x 40 x 40 mm block of bone (a box, each face a grid)
  canal.stl        the canal to protect inside it: a closed cylinder, R 6 mm, 60 mm long
  organ_sphere.stl a sphere, R 30 mm (an organ, or a tumour's margin)
  organ_ellipsoid.stl an ellipsoid, semi-axes 40, 25, 15 mm

Each is closed and oriented outwards (MuJoCo refuses a negative volume), in metres, about
its own centre. `--sphere-triangles N` writes one sphere of about N triangles instead (the
benchmark's 1 k, 10 k and 100 k meshes). Usage:

  tools/anatomy_meshes.py [--out DIR] [--obj] [--sphere-triangles N --name FILE]
"""
import argparse
import math
import os
import struct


def write_stl(path, tris):
    with open(path, "wb") as f:
        f.write(b"vfsim procedural anatomy".ljust(80, b" "))
        f.write(struct.pack("<I", len(tris)))
        for a, b, c in tris:
            u = [b[i] - a[i] for i in range(3)]
            v = [c[i] - a[i] for i in range(3)]
            n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
            ln = math.sqrt(sum(x * x for x in n)) or 1.0
            f.write(struct.pack("<12fH", *[x / ln for x in n], *a, *b, *c, 0))


def write_obj(path, tris):
    index, verts, faces = {}, [], []
    for t in tris:
        face = []
        for p in t:
            key = tuple(round(x, 12) for x in p)
            if key not in index:
                index[key] = len(verts) + 1
                verts.append(p)
            face.append(index[key])
        faces.append(face)
    with open(path, "w") as f:
        f.write("# vfsim procedural anatomy\n")
        for p in verts:
            f.write("v %.9g %.9g %.9g\n" % p)
        for a, b, c in faces:
            f.write("f %d %d %d\n" % (a, b, c))


def quad(tris, a, b, c, d):
    """a b c d counter-clockwise seen from outside."""
    tris.append((a, b, c))
    tris.append((a, c, d))


def box(half, cells):
    """A box of half-extents `half`, each face a cells x cells grid."""
    tris = []
    for axis in range(3):
        for sign in (-1, 1):
            u_ax, v_ax = (axis + 1) % 3, (axis + 2) % 3
            if sign < 0:
                u_ax, v_ax = v_ax, u_ax

            def point(i, j):
                p = [0.0, 0.0, 0.0]
                p[axis] = sign * half[axis]
                p[u_ax] = -half[u_ax] + 2 * half[u_ax] * i / cells
                p[v_ax] = -half[v_ax] + 2 * half[v_ax] * j / cells
                return tuple(p)

            for i in range(cells):
                for j in range(cells):
                    quad(tris, point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1))
    return tris


def cylinder(radius, half_length, segments, rings):
    """A closed cylinder about z: the side in `rings` bands, each cap a fan."""
    tris = []
    def ring(k, z):  # k modulo segments: the seam's vertices are the same numbers
        a = 2 * math.pi * (k % segments) / segments
        return (radius * math.cos(a), radius * math.sin(a), z)
    for r in range(rings):
        z0 = -half_length + 2 * half_length * r / rings
        z1 = -half_length + 2 * half_length * (r + 1) / rings
        for k in range(segments):
            quad(tris, ring(k, z0), ring(k + 1, z0), ring(k + 1, z1), ring(k, z1))
    top, bottom = (0.0, 0.0, half_length), (0.0, 0.0, -half_length)
    for k in range(segments):
        tris.append((top, ring(k, half_length), ring(k + 1, half_length)))
        tris.append((bottom, ring(k + 1, -half_length), ring(k, -half_length)))
    return tris


def ellipsoid(semi, stacks, slices):
    """A UV ellipsoid: its vertices on the surface, `stacks` bands pole to pole."""
    def point(i, j):
        if i in (0, stacks):  # the poles: one vertex each
            return (0.0, 0.0, semi[2] * (1 if i == 0 else -1))
        theta = math.pi * i / stacks
        phi = 2 * math.pi * (j % slices) / slices  # the seam's vertices are the same numbers
        return (semi[0] * math.sin(theta) * math.cos(phi), semi[1] * math.sin(theta) * math.sin(phi),
                semi[2] * math.cos(theta))

    tris = []
    for i in range(stacks):
        for j in range(slices):
            a, b, c, d = point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1)
            if i == 0:
                tris.append((a, b, c))
            elif i == stacks - 1:
                tris.append((a, b, d))
            else:
                quad(tris, a, b, c, d)
    return tris


def sphere_of(triangles, radius=0.03):
    """A UV sphere of about `triangles` triangles (2 * stacks * slices, slices = 2 stacks)."""
    stacks = max(3, round(math.sqrt(triangles / 4)))
    return ellipsoid((radius, radius, radius), stacks, 2 * stacks)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "models",
                                                  "anatomy"))
    ap.add_argument("--obj", action="store_true", help="write each as .obj beside its .stl")
    ap.add_argument("--sphere-triangles", type=int, help="write one sphere of about this many triangles")
    ap.add_argument("--name", default="sphere.stl", help="its file name, with --sphere-triangles")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    if args.sphere_triangles:
        meshes = {args.name[:-4]: sphere_of(args.sphere_triangles)}
    else:
        meshes = {
            "bone_block": box((0.030, 0.020, 0.020), 6),
            "canal": cylinder(0.006, 0.030, 48, 6),
            "organ_sphere": ellipsoid((0.030, 0.030, 0.030), 24, 48),
            "organ_ellipsoid": ellipsoid((0.040, 0.025, 0.015), 24, 48),
        }
    for name, tris in meshes.items():
        write_stl(os.path.join(args.out, name + ".stl"), tris)
        if args.obj:
            write_obj(os.path.join(args.out, name + ".obj"), tris)


if __name__ == "__main__":
    main()

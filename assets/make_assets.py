#!/usr/bin/env python3
"""Writes the body meshes of the cases (OBJ, outward normals, centroid at the origin).

Run from this folder: python3 make_assets.py. The files are committed; this script says how
they were made. 2D bodies are prisms along y (thickness 0.1 m); flotsam uses their y = 0
cross-section.
"""
import math


def write_obj(name, comment, vertices, faces):
    with open(name, "w") as f:
        f.write(f"# {comment}\n# Faces wound counter-clockwise seen from outside (outward normals).\n")
        for v in vertices:
            f.write("v %.9g %.9g %.9g\n" % v)
        for t in faces:
            f.write("f %d %d %d\n" % tuple(i + 1 for i in t))


def box(lx, ly, lz):
    x, y, z = lx / 2, ly / 2, lz / 2
    v = [(-x, -y, -z), (x, -y, -z), (x, y, -z), (-x, y, -z),
         (-x, -y, z), (x, -y, z), (x, y, z), (-x, y, z)]
    f = [(0, 3, 2), (0, 2, 1), (4, 5, 6), (4, 6, 7), (0, 1, 5), (0, 5, 4),
         (1, 2, 6), (1, 6, 5), (2, 3, 7), (2, 7, 6), (3, 0, 4), (3, 4, 7)]
    return v, f


def prism(outline, thickness=0.1):
    """Extrudes a counter-clockwise (x, z) polygon along y; the polygon's centroid goes to x = z = 0."""
    n = len(outline)
    a = sum(outline[i][0] * outline[(i + 1) % n][1] - outline[(i + 1) % n][0] * outline[i][1]
            for i in range(n)) / 2
    cx = sum((outline[i][0] + outline[(i + 1) % n][0]) *
             (outline[i][0] * outline[(i + 1) % n][1] - outline[(i + 1) % n][0] * outline[i][1])
             for i in range(n)) / (6 * a)
    cz = sum((outline[i][1] + outline[(i + 1) % n][1]) *
             (outline[i][0] * outline[(i + 1) % n][1] - outline[(i + 1) % n][0] * outline[i][1])
             for i in range(n)) / (6 * a)
    h = thickness / 2
    # Counter-clockwise in (x, z) seen with x right and z up is seen from -y; the face at y = -h
    # points to -y, so it keeps the order, the face at y = +h reverses it.
    v = [(x - cx, -h, z - cz) for x, z in outline] + [(x - cx, h, z - cz) for x, z in outline]
    f = [(0, i, i + 1) for i in range(1, n - 1)]
    f += [(n, n + i + 1, n + i) for i in range(1, n - 1)]
    for i in range(n):
        j = (i + 1) % n
        f += [(i, n + i, n + j), (i, n + j, j)]
    return v, f, (cx, cz)


if __name__ == "__main__":
    write_obj("cube-0.05.obj", "A cube of 0.05 m, centred at the origin (floating-cube).", *box(0.05, 0.05, 0.05))
    write_obj("cube-0.02.obj", "A cube of 0.02 m, centred at the origin (sinking-cube, Wu et al. 2014).",
              *box(0.02, 0.02, 0.02))
    v, f = box(0.049, 0.1, 0.024)
    write_obj("block-0.049x0.024-prism.obj",
              "A 0.049 x 0.024 m block (x, z) extruded along y, centred (rising-block, 2D).", v, f)
    v, f = box(0.02, 0.1, 0.4)
    write_obj("gate-0.02x0.4-prism.obj", "A gate 0.02 m thick and 0.4 m high, extruded along y, centred.", v, f)
    # Symmetric wedge (Yettou et al. 2006): deadrise 25 deg, breadth 1.2 m, keel down.
    hb = 0.6
    top = hb * math.tan(math.radians(25))
    v, f, c = prism([(0.0, 0.0), (hb, top), (-hb, top)])
    write_obj("wedge-25deg-1.2m-prism.obj",
              "Wedge of 25 deg deadrise and 1.2 m breadth (keel down), prism along y, centroid at the "
              "origin: the keel is %.9g m below it." % c[1], v, f)
    # Asymmetric-case wedge of the paper (Sec. III.A): deadrise 20 deg, base 0.61 m, height 0.111 m.
    hb = 0.305
    top = hb * math.tan(math.radians(20))
    v, f, c = prism([(0.0, 0.0), (hb, top), (-hb, top)])
    write_obj("wedge-20deg-0.61m-prism.obj",
              "Wedge of 20 deg deadrise, base 0.61 m, height %.4f m (keel down), prism along y, "
              "centroid at the origin: the keel is %.9g m below it." % (top, c[1]), v, f)
    # Stress cases (cases/stress): a 0.04 m square, and a plate thinner than 2h, both 2D prisms.
    v, f = box(0.04, 0.1, 0.04)
    write_obj("square-0.04-prism.obj", "A 0.04 m square (x, z) extruded along y, centred (stress cases, 2D).", v, f)
    v, f = box(0.12, 0.1, 0.006)
    write_obj("plate-0.12x0.006-prism.obj",
              "A plate 0.12 m long and 0.006 m thick (x, z), extruded along y, centred (stress: thin-plate).",
              v, f)

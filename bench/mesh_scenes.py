#!/usr/bin/env python3
"""Writes the mesh benchmark scenes of issue 11 into a folder (they are too big to keep):

  mesh_1m.pov         a mesh2 sphere of about 1 M triangles (a latitude-longitude grid with
                      wavy radius, so every triangle is distinct), one light, a floor;
  mesh_instances.pov  a 100 k-triangle mesh2 declared once and placed 100 times.

Then time them side by side with POV-Ray (640x480, +A0.3, 2 threads), e.g.
  python3 bench/mesh_scenes.py /tmp/meshbench
  python3 bench/compare_povray.py --snell build/release/snell --runs 1 \\
      /tmp/meshbench/mesh_1m.pov /tmp/meshbench/mesh_instances.pov
"""

import math
import os
import sys

HEADER = """#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4.5> look_at <0, 0, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, -1.2 pigment { color rgb 0.7 } }
"""


def sphere_mesh(f, name, nu, nv):
    """A declared mesh2 of 2 * nu * (nv - 1) triangles."""
    f.write("#declare %s = mesh2 {\n  vertex_vectors { %d,\n" % (name, nu * (nv - 1) + 2))
    f.write("    <0, 1, 0>, <0, -1, 0>")
    for j in range(1, nv):
        th = math.pi * j / nv
        for i in range(nu):
            ph = 2 * math.pi * i / nu
            r = 1 + 0.03 * math.sin(7 * ph) * math.sin(5 * th)
            f.write(",\n    <%.6f, %.6f, %.6f>" % (r * math.sin(th) * math.cos(ph),
                                                   r * math.cos(th),
                                                   r * math.sin(th) * math.sin(ph)))
    f.write("\n  }\n")
    faces = []

    def v(i, j):  # ring j (1..nv-1), column i
        return 2 + (j - 1) * nu + i % nu
    for i in range(nu):
        faces.append((0, v(i + 1, 1), v(i, 1)))
        faces.append((1, v(i, nv - 1), v(i + 1, nv - 1)))
    for j in range(1, nv - 1):
        for i in range(nu):
            faces.append((v(i, j), v(i + 1, j), v(i + 1, j + 1)))
            faces.append((v(i, j), v(i + 1, j + 1), v(i, j + 1)))
    f.write("  face_indices { %d" % len(faces))
    for a, b, c in faces:
        f.write(",\n    <%d, %d, %d>" % (a, b, c))
    f.write("\n  }\n}\n")
    return len(faces)


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "."
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "mesh_1m.pov"), "w") as f:
        f.write(HEADER)
        n = sphere_mesh(f, "Ball", 1000, 501)
        f.write("object { Ball pigment { color rgb <0.9, 0.6, 0.3> } finish { phong 0.4 } }\n")
    print("mesh_1m.pov: %d triangles" % n)
    with open(os.path.join(out, "mesh_instances.pov"), "w") as f:
        f.write(HEADER)
        n = sphere_mesh(f, "Ball", 317, 159)
        for k in range(100):
            x, z = k % 10 - 4.5, k // 10 - 4.5
            f.write("object { Ball scale 0.22 translate <%.2f, -0.5, %.2f> "
                    "pigment { color rgb <0.4, 0.7, 0.9> } }\n" % (x * 0.5, z * 0.5))
    print("mesh_instances.pov: 100 instances of %d triangles" % n)


if __name__ == "__main__":
    main()

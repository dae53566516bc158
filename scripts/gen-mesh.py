#!/usr/bin/env python3
"""Write a tessellated terrain as an OBJ file: an N x N grid of cells over [-1, 1]^2 in
x and z, two triangles a cell (2 N^2 triangles), heights y = h(x, z) and the surface's
vertex normals (vn), faces counter-clockwise seen from above.

    scripts/gen-mesh.py N OUT.obj        (N = 708 gives 1,002,528 triangles)
"""
import math
import sys


def height(x, z):
    return 0.25 * math.sin(3.0 * x) * math.cos(2.0 * z) + 0.1 * math.sin(7.0 * x + 5.0 * z)


def normal(x, z):
    # The gradient of y - h(x, z), by the derivative of h.
    hx = 0.75 * math.cos(3.0 * x) * math.cos(2.0 * z) + 0.7 * math.cos(7.0 * x + 5.0 * z)
    hz = -0.5 * math.sin(3.0 * x) * math.sin(2.0 * z) + 0.5 * math.cos(7.0 * x + 5.0 * z)
    n = (-hx, 1.0, -hz)
    length = math.sqrt(sum(c * c for c in n))
    return tuple(c / length for c in n)


def main():
    if len(sys.argv) == 2 and sys.argv[1] in ("-h", "--help"):
        print(__doc__)
        return
    if len(sys.argv) != 3 or not sys.argv[1].isdigit():
        sys.exit(__doc__)
    n = int(sys.argv[1])
    if n < 1:
        sys.exit("N must be at least 1")
    out = []
    side = n + 1
    for i in range(side):
        for j in range(side):
            x, z = -1.0 + 2.0 * j / n, -1.0 + 2.0 * i / n
            out.append(f"v {x:.6f} {height(x, z):.6f} {z:.6f}\n")
    for i in range(side):
        for j in range(side):
            x, z = -1.0 + 2.0 * j / n, -1.0 + 2.0 * i / n
            nx, ny, nz = normal(x, z)
            out.append(f"vn {nx:.6f} {ny:.6f} {nz:.6f}\n")
    for i in range(n):
        for j in range(n):
            a = i * side + j + 1
            b, c, d = a + 1, a + side, a + side + 1
            # Seen from above (+y), a -> c -> b and b -> c -> d run counter-clockwise.
            out.append(f"f {a}//{a} {c}//{c} {b}//{b}\n")
            out.append(f"f {b}//{b} {c}//{c} {d}//{d}\n")
    with open(sys.argv[2], "w") as f:
        f.writelines(out)


if __name__ == "__main__":
    main()

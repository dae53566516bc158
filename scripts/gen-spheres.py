#!/usr/bin/env python3
"""Write a raytree scene of N random spheres to stdout: the benchmark of how render time
grows with the object count.

The spheres lie scattered on a floor, as in the cover scene of Ray Tracing in One
Weekend: one per cell of a square grid over the same 20 x 20 area whatever N is, jittered
within the cell, so the picture is a carpet of balls that only gets finer as N grows.
A quarter of them are mirrors."""
import math
import random
import sys

if len(sys.argv) == 2 and sys.argv[1] in ("-h", "--help"):
    print(__doc__ + "\n\n    scripts/gen-spheres.py N > SCENE.toml")
    sys.exit()
if len(sys.argv) != 2 or not sys.argv[1].isdigit() or int(sys.argv[1]) < 1:
    sys.exit(__doc__ + "\n\n    scripts/gen-spheres.py N > SCENE.toml   (N at least 1)")
n = int(sys.argv[1])
rng = random.Random(n)
side = math.ceil(math.sqrt(n))
cell = 20.0 / side
radius = 0.35 * cell

# A top-level array must come before the first table header.
print(f"# {n} random spheres on a floor (scripts/gen-spheres.py {n})")
print("spheres = [")
for i in range(n):
    gx, gz = i % side, i // side
    x = -10 + (gx + 0.5 + rng.uniform(-0.1, 0.1)) * cell
    z = -10 + (gz + 0.5 + rng.uniform(-0.1, 0.1)) * cell
    r = radius * rng.uniform(0.7, 1.0)
    material = "mirror" if i % 4 == 0 else f"matte{i % 3}"
    # Compact: a 100,000-sphere file is read in a fraction of its render time.
    print(f'{{center=[{x:.4f},{r:.4f},{z:.4f}],radius={r:.4f},material="{material}"}},')
print("]")
print("""
[camera]
eye = [0, 9, 16]
look_at = [0, 0, 0]
fov = 50
width = 1920
height = 1080

[render]
max_depth = 3
background = [0.5, 0.7, 1.0]

[[lights]]
position = [10, 15, 10]

[[lights]]
position = [-12, 8, 6]
intensity = 0.5

[materials.matte0]
color = [0.8, 0.5, 0.3]
[materials.matte1]
color = [0.3, 0.7, 0.4]
[materials.matte2]
color = [0.4, 0.4, 0.8]
[materials.mirror]
color = [0.9, 0.9, 0.9]
diffuse = 0.1
reflection = 0.7

[materials.ground]
color = [0.5, 0.5, 0.5]
specular = 0

[[planes]]
point = [0, 0, 0]
normal = [0, 1, 0]
material = "ground"
""")

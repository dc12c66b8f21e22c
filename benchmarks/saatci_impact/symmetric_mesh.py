"""Unstructured, mirror-symmetric triangle meshes of rectangles for the Toronto scenes, made
with Gmsh (make_scene.py uses them).

Why: the generated rectangle mesh splits every square along the same diagonal, so diagonal
cracks can only lean one way and the beam fails on one side of a symmetric blow (issue 11,
observation 6). These meshes have no preferred edge direction and are exact mirror images
about the rectangle's vertical centre line:
- Gmsh's Delaunay algorithm (Mesh.Algorithm = 5) meshes the right half. Its edge directions
  are spread evenly over 0-180 degrees (beam, 25 mm: 52 % of the edges within 15 degrees of
  0, 60 or 120 degrees, 50 % for uniform directions); Frontal-Delaunay (6) gives, in a
  rectangle, a near-equilateral lattice aligned with the faces (95 %), i.e. three preferred
  crack directions.
- the left half is a copy of it mirrored about x = 0 (Periodic Surface ... Affine), so a
  crack path on one side has its mirror image on the other. The price: the centre line is
  a straight line of edges (a vertical joint line through the whole depth at midspan).
- extra boundary vertices where other bodies' edges touch (plate, supports, hold-downs) and
  a vertex at the bottom of the centre line (the midspan deflection probe).

Meshes are written as MSH 2.2 (what deal.II's GridIn::read_msh reads), without the $Periodic
section (see drop_periodic_section), with the .geo recipe beside them; for a .geo that is unchanged and a .msh that exists, Gmsh is not run, so the
shipped meshes are used as they are. Another Gmsh version may give another mesh: the shipped
ones were made with Gmsh 4.8.4."""
import os
import shutil
import subprocess


def number(x):
    return format(x, ".12g")


def symmetric_rectangle_geo(description, half_width, height, element_size,
                            bottom_marks=(), top_marks=()):
    """The .geo text of the rectangle [-half_width, half_width] x [0, height], meshed
    unstructured and mirror-symmetric about x = 0. bottom_marks, top_marks: x > 0 where the
    bottom or top face gets a vertex (mirrored to -x)."""
    n = number
    bottom = sorted(x for x in bottom_marks if 0 < x < half_width)
    top = sorted((x for x in top_marks if 0 < x < half_width), reverse=True)
    # right half, counter-clockwise from the bottom of the centre line
    corners = ([(0.0, 0.0)] + [(x, 0.0) for x in bottom] + [(half_width, 0.0), (half_width, height)] +
               [(x, height) for x in top] + [(0.0, height)])
    k = len(corners)  # points 1..k; the centre line is line k (point k to point 1)
    lines = []
    lines.append(f"// {description}")
    lines.append("// Made by benchmarks/saatci_impact/make_scene.py (symmetric_mesh.py); the .msh beside it with")
    lines.append("//   gmsh -2 -format msh22 -o <name>.msh <name>.geo        (Gmsh 4.8.4)")
    lines.append("// Unstructured (Delaunay: no preferred edge direction) on the right half; the left half is")
    lines.append("// its mirror image about x = 0, so the mesh is mirror-symmetric about its centre line.")
    lines.append(f"h = {n(element_size)};")
    lines.append("Mesh.Algorithm = 5;     // Delaunay")
    lines.append("Mesh.RandomSeed = 1;    // fixed, so that the mesh is reproducible")
    lines.append("Mesh.MshFileVersion = 2.2;")
    for i, (x, y) in enumerate(corners, start=1):
        lines.append(f"Point({i}) = {{{n(x)}, {n(y)}, 0, h}};")
    for i in range(1, k):
        lines.append(f"Line({i}) = {{{i}, {i + 1}}};")
    lines.append(f"Line({k}) = {{{k}, 1}};")
    lines.append(f"Curve Loop(1) = {{{', '.join(str(i) for i in range(1, k + 1))}}};")
    lines.append("Plane Surface(1) = {1};")
    # the left half: point 1 and point k (on the centre line) are shared; the others mirrored
    mirror_point = {1: 1, k: k}
    for i in range(2, k):
        mirror_point[i] = 100 + i
        x, y = corners[i - 1]
        lines.append(f"Point({100 + i}) = {{{n(-x)}, {n(y)}, 0, h}};")
    for i in range(1, k):
        lines.append(f"Line({100 + i}) = {{{mirror_point[i]}, {mirror_point[i + 1]}}};")
    left_loop = [f"-{k}"] + [f"-{100 + i}" for i in range(k - 1, 0, -1)]
    lines.append(f"Curve Loop(2) = {{{', '.join(left_loop)}}};")
    lines.append("Plane Surface(2) = {2};")
    mirror = "Affine{-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}"
    lines.append(f"Periodic Curve{{{', '.join(str(100 + i) for i in range(1, k))}}} = "
                 f"{{{', '.join(str(i) for i in range(1, k))}}} {mirror};")
    lines.append(f"Periodic Surface{{2}} = {{1}} {mirror};")
    lines.append('Physical Surface("body", 1) = {1, 2};')
    return "\n".join(lines) + "\n"


def make_mesh(geo_path, geo_text, remesh=False):
    """Writes geo_text to geo_path and makes the .msh beside it with Gmsh, unless the .geo
    is unchanged and the .msh exists (and remesh is false). Returns the .msh path."""
    msh_path = os.path.splitext(geo_path)[0] + ".msh"
    unchanged = os.path.exists(geo_path) and open(geo_path).read() == geo_text
    if unchanged and os.path.exists(msh_path) and not remesh:
        return msh_path
    os.makedirs(os.path.dirname(geo_path) or ".", exist_ok=True)
    with open(geo_path, "w") as f:
        f.write(geo_text)
    gmsh = shutil.which("gmsh")
    if gmsh is None:
        raise SystemExit(f"make_scene.py: {msh_path} must be made but gmsh is not installed")
    subprocess.run([gmsh, "-2", "-format", "msh22", "-o", msh_path, geo_path], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    drop_periodic_section(msh_path)
    return msh_path


def drop_periodic_section(msh_path):
    """Removes the $Periodic section (the node pairs of the mirror copy): Gmsh writes its pairs
    in an order that changes from run to run, and the reader does not use it; without it the
    .msh is the same file on every run."""
    text = open(msh_path).read()
    start = text.find("$Periodic\n")
    if start >= 0:
        end = text.index("$EndPeriodic\n", start) + len("$EndPeriodic\n")
        with open(msh_path, "w") as f:
            f.write(text[:start] + text[end:])


def count_triangles(msh_path):
    """The number of triangles (element type 2) in an MSH 2.2 file."""
    lines = open(msh_path).read().split("\n")
    start = lines.index("$Elements")
    n = int(lines[start + 1])
    return sum(1 for line in lines[start + 2:start + 2 + n] if line.split()[1] == "2")

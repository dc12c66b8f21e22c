#!/usr/bin/env python3
"""Writes the scene of a Toronto drop-weight test (Saatci & Vecchio 2009: SS1a, SS2a or SS3a),
first impact alone (211 kg at 8.0 m/s), in one file (parameters/ss2a.prm holds the same beam and
bodies, with the three impacts of the test: see --shipped): the whole beam on its supports under
its hold-downs, the plate, the drop-weight as a body. What differs between the
specimens (stirrup spacing, concrete) comes from ../saatci_static/specimens.py, a copy of
../../../shared/data/saatci2009/specimens.csv; the measured first-impact response from
first_impact_results.csv is quoted in the header.

usage: make_scene.py SPECIMEN [AGGREGATE_SIZE=0.01] [END_TIME=0.03] [NAME=specimen in lower case]
                     [--element-size H=0.025] [--output FILE] [--mesh-dir DIR] [--remesh]
                     [--structured | --structured-steel] [--no-stirrups]
(AGGREGATE_SIZE 0: no aggregate interlock, the paper's model; --no-stirrups: the beam without
its stirrups, their bar line left out)

       make_scene.py --shipped
writes the shipped scenes instead: parameters/saatci_common.prm, the fragment the three
specimens share (bodies, meshes, steels, the longitudinal bars, output, and the test's three
impacts: 211 kg, 600 kg, 600 kg at 8.0 m/s, each ended at rest after a settling stage;
doc/impact_sequences.md), and parameters/ss1a.prm, ss2a.prm, ss3a.prm, each its concrete and
its stirrups and 'include saatci_common.prm'. The other arguments then keep their defaults.

The bodies are unstructured, mirror-symmetric Gmsh meshes (symmetric_mesh.py): the beam at
element size H, the plate, supports and hold-downs at H, the drop-weight at 2 H. Their .geo
and .msh files go to DIR (default parameters/meshes, named after the body and its element
size, e.g. beam_25mm.msh); Gmsh runs only for a mesh that is not there yet or whose .geo
changed (or with --remesh). The scene is written to FILE (default: standard output, for a
scene in parameters/) and names the meshes relative to FILE's folder. --structured: every body
a generated rectangle as before (each square split along the same diagonal), for comparison;
--structured-steel: only the steel bodies.
"""
import argparse
import re
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "saatci_static"))
from specimens import SPECIMENS, bar_sections, concrete_of, steel_sections  # noqa: E402
from symmetric_mesh import count_triangles, make_mesh, symmetric_rectangle_geo  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
PARAMETERS = os.path.normpath(os.path.join(HERE, "..", "..", "parameters"))

# measured first impact (secondary transcription; ../../../shared/data/saatci2009)
MEASURED = {
    "SS1a": "# Measured (secondary): peak midspan deflection 12.1 mm, residual 0.9 mm, peak support\n# reaction 356 kN.\n",
    "SS2a": "# Measured (secondary): peak midspan deflection 10.0 mm, residual 0.5 mm, peak support\n# reaction 327 kN.\n",
    "SS3a": "# Measured (secondary): peak impact force 1421 kN (deflection and reaction not available\n# here).\n",
}

arguments = argparse.ArgumentParser(description="Writes a Toronto drop-weight scene.")
arguments.add_argument("specimen", choices=sorted(SPECIMENS), nargs="?", default="SS2a")
arguments.add_argument("aggregate_size", nargs="?", type=float, default=0.01)
arguments.add_argument("end_time", nargs="?", type=float, default=0.03)
arguments.add_argument("scene_name", nargs="?", default=None)
arguments.add_argument("--element-size", type=float, default=0.025,
                       help="element size of the beam, the plate, supports and hold-downs [m]")
arguments.add_argument("--output", default=None, help="scene file (default: standard output)")
arguments.add_argument("--mesh-dir", default=os.path.join(PARAMETERS, "meshes"))
arguments.add_argument("--remesh", action="store_true", help="run Gmsh even if the .msh exists")
arguments.add_argument("--structured", action="store_true",
                       help="the earlier generated rectangle meshes (every square split along "
                       "the same diagonal; for comparison) instead of the Gmsh meshes")
arguments.add_argument("--structured-steel", action="store_true",
                       help="the Gmsh mesh for the beam only; the steel bodies as rectangles")
arguments.add_argument("--supports", choices=("fixed", "as-built"), default="fixed",
                       help="fixed: the supports and hold-downs are rigid blocks fixed in space "
                       "(they clamp the beam ends over their width); as-built: elastic steel "
                       "blocks on the bearings of the test rig, a pin under the left support and "
                       "a roller under the right one, the hold-downs on rollers at their tops, so "
                       "that the beam can turn on them and slide but not lift")
arguments.add_argument("--bond-zones", action="store_true",
                       help="the open crossings of a bar within l_cr / 2 of each other pull out as one "
                            "crack ('Pull-out zone = crack spacing', doc/theory/reinforcement.md 5.9; "
                            "not mesh-converged yet: doc/validation_impact.md)")
arguments.add_argument("--chord-crack-spacing", type=float, default=0.0,
                       help="l_cr [m] of the bottom and top bars in the adjacent-crack reduction "
                       "(default 0: the paper's h / 2 at each crossing; 0.18 was the shipped value "
                       "before session 21); the stirrups keep 0.18 m")
arguments.add_argument("--bond-slip", action="store_true",
                       help="every bar line on its own nodes, tied to the concrete by bond-slip "
                       "('Bond model = bond-slip', doc/theory/bonded_bars.md; its 'Crack spacing' "
                       "and strain probe, which are of the embedded bars, left out)")
arguments.add_argument("--no-stirrups", action="store_true",
                       help="the beam without its stirrups: no 'Bar stirrups' line, Bars = bottom, top")
arguments.add_argument("--shipped", action="store_true",
                       help="write parameters/saatci_common.prm and parameters/ss1a.prm, ss2a.prm, "
                       "ss3a.prm (the three impacts of each test)")
args = arguments.parse_args()


def shipped_scenes():
    """The three shipped scenes from one fragment: runs this script for each specimen and
    splits its scene into what differs (name, concrete, stirrups) and what does not."""
    import subprocess
    specimen_sections = ("subsection Material concrete", "subsection Bar stirrups")
    common = None
    for specimen_name in sorted(SPECIMENS):
        scene = subprocess.run([sys.executable, os.path.abspath(__file__), specimen_name,
                                "--supports", args.supports],
                               check=True, capture_output=True, text=True).stdout
        blocks = scene.strip("\n").split("\n\n")
        header, rest = blocks[0], blocks[1:]
        comment = "\n".join(l for l in header.split("\n") if l.startswith("#"))
        lists = [l for l in header.split("\n") if not l.startswith("#") and not l.startswith("set Name")]
        own, shared = [], ["\n".join(lists)]
        for block in rest:
            (own if any(h in block for h in specimen_sections)
             else shared).append(block)
        shared = [b.replace("  set Directory        = output/" + specimen_name.lower() + "\n", "")
                  for b in shared]
        text = "\n\n".join(shared)
        if common is None:
            common = text
        elif text != common:
            raise SystemExit("make_scene.py --shipped: the specimens differ outside their concrete "
                             "and stirrups; the fragment cannot hold it")
        comment = comment.replace("first impact: a 211 kg\n# drop-weight at 8.0 m/s",
                                  "its three impacts: 211 kg,\n# then 600 kg twice, each at 8.0 m/s,")
        with open(os.path.join(PARAMETERS, specimen_name.lower() + ".prm"), "w") as f:
            f.write(comment + "\n# What the three specimens share is in saatci_common.prm "
                    "(benchmarks/saatci_impact/make_scene.py --shipped).\n"
                    f"set Name = {specimen_name.lower()}\ninclude saatci_common.prm\n\n" +
                    "\n\n".join(own) + "\n")
    impacts = "\n\n".join(IMPACT_SECTION.format(k=k, mass=mass, duration=duration)
                          for k, mass, duration in ((1, 211, 0.06), (2, 600, 0.1), (3, 600, 0.1)))
    with open(os.path.join(PARAMETERS, "saatci_common.prm"), "w") as f:
        f.write(COMMON_HEADER + common.replace(TIME_SECTION_FIRST_IMPACT, TIME_SECTION_SEQUENCE) +
                "\n\n" + SEQUENCE_SECTION + "\n\n" + impacts + "\n")


COMMON_HEADER = """# What the Toronto a-series scenes (parameters/ss1a.prm, ss2a.prm, ss3a.prm) share: the
# bodies on their Gmsh meshes, the steels and longitudinal bars, contact, output, and the
# impact sequence of the test (Saatci & Vecchio 2009): 211 kg, then 600 kg twice, each at
# 8.0 m/s on the beam the earlier impacts left. Each stage ends once the beam is at rest
# (kinetic energy below 1 J and midspan speed below 5 mm/s for 2 ms, after the rebounded
# weight was lifted away) or after 60 ms (211 kg) or 100 ms (600 kg: the weight stays about
# 40 ms on the plate). The beam first rebounds freely (as a lightly damped beam does; the
# rebound closes the cracks the impact opened), and from the top of that rebound it is
# brought to rest by kinetic damping (every velocity set to zero at each peak of the kinetic
# energy of the centre of mass): it has no coefficient, so the soft beam of the
# later impacts (a 7 Hz mode) is not overdamped by a rate chosen for the uncracked one, as
# the viscous 200 1/s of sessions 9-22 was (its third stage crept back at 0.3 m/s for 60 ms
# and ended by its maximum duration; doc/impact_sequences.md, sessions 23 and 24). A damaged beam
# creeps at 1-4 mm/s once settled, so the speed limit is 5 mm/s rather than 1 mm/s. The 600 kg weight keeps the 300 x 200 mm block and its mesh
# (denser; a taller block would need another mesh). Included by the specimen files; written
# by benchmarks/saatci_impact/make_scene.py --shipped. doc/impact_sequences.md.
"""
TIME_SECTION_FIRST_IMPACT = """subsection Time
  set End time      = 0.03
  set Safety factor = 0.75
end"""
TIME_SECTION_SEQUENCE = """subsection Time
  set End time      = 0.3
  set Safety factor = 0.75
end"""
SEQUENCE_SECTION = """subsection Impact sequence
  set Midspan probe = midspan_deflection
  set Removal lift  = 1
end"""
IMPACT_SECTION = """subsection Impact {k}
  set Drop-weight mass      = {mass}
  set Speed                 = 8
  set Starting gap          = 0.001
  set Maximum duration      = {duration}
  set Rest kinetic energy   = 1
  set Rest midspan velocity = 0.005
  set Rest time             = 0.002
  set Settling method       = kinetic
  set Settling start        = rebound
end"""

if args.shipped:
    shipped_scenes()
    sys.exit(0)
name = args.specimen
specimen = SPECIMENS[name]
concrete = concrete_of(specimen)
aggregate_size = args.aggregate_size
end_time = args.end_time
scene_name = args.scene_name or name.lower()
h = args.element_size
scene_dir = os.path.dirname(os.path.abspath(args.output)) if args.output else PARAMETERS


def mesh_of(body, description, half_width, height, element_size, bottom_marks=(), top_marks=()):
    """Makes (or finds) the symmetric mesh of one body shape; returns its path relative to the
    scene's folder and its number of triangles."""
    geo = os.path.join(args.mesh_dir, f"{body}_{1e3 * element_size:g}mm.geo")
    text = symmetric_rectangle_geo(description, half_width, height, element_size,
                                   bottom_marks, top_marks)
    msh = make_mesh(geo, text, args.remesh)
    return os.path.relpath(msh, scene_dir), count_triangles(msh)


def rectangle_body(lower_left, upper_right, element_size):
    """The body entries of a generated rectangle mesh, and its number of triangles (cells per
    direction rounded up, as source/mesh/body_mesh.cc does)."""
    cells = [math.ceil((upper_right[i] - lower_left[i]) / element_size - 1e-9) for i in (0, 1)]
    entries = (f"  set Lower left corner  = {lower_left[0]:g}, {lower_left[1]:g}\n"
               f"  set Upper right corner = {upper_right[0]:g}, {upper_right[1]:g}\n"
               f"  set Element size       = {element_size:g}\n")
    return entries, 2 * cells[0] * cells[1]


def gmsh_body(mesh_file, offset=None):
    return (f"  set Mesh      = gmsh\n  set Mesh file = {mesh_file}\n" +
            (f"  set Offset    = {offset}\n" if offset else ""))


RECTANGLES = [("beam", (-2.44, 0), (2.44, 0.41), h), ("plate", (-0.15, 0.41), (0.15, 0.46), h),
              ("weight", (-0.15, 0.461), (0.15, 0.661), 2 * h),
              ("left_support", (-1.55, -0.05), (-1.45, 0), h), ("right_support", (1.45, -0.05), (1.55, 0), h),
              ("left_hold", (-1.55, 0.41), (-1.45, 0.46), h), ("right_hold", (1.45, 0.41), (1.55, 0.46), h)]
if args.structured:
    body_entries = {}
    n_triangles = 0
    for body, lower_left, upper_right, size in RECTANGLES:
        body_entries[body], count = rectangle_body(lower_left, upper_right, size)
        n_triangles += count
    mesh_comment = ("# Meshes: generated rectangles, every square split along the same diagonal (for\n"
                    "# comparison with the shipped Gmsh meshes);\n# element size "
                    f"{1e3 * h:g} mm ({format(n_triangles, ',').replace(',', ' ')} triangles; the drop-weight "
                    f"{2e3 * h:g} mm).\n")
else:
    # beam: vertices where the supports (bottom) and the plate and hold-downs (top) end
    beam_mesh, beam_triangles = mesh_of(
        "beam", "Toronto beam, 4.88 m x 410 mm, centred on midspan x = 0", 2.44, 0.41, h,
        bottom_marks=(1.45, 1.55), top_marks=(0.15, 1.45, 1.55))
    plate_mesh, plate_triangles = mesh_of(
        "plate", "impact plate, 300 x 50 mm, centred on x = 0", 0.15, 0.05, h)
    block_mesh, block_triangles = mesh_of(
        "block", "support or hold-down block, 100 x 50 mm, centred on x = 0", 0.05, 0.05, h)
    weight_mesh, weight_triangles = mesh_of(
        "weight", "drop-weight, 300 x 200 mm, centred on x = 0", 0.15, 0.2, 2 * h)
    n_triangles = beam_triangles + plate_triangles + 4 * block_triangles + weight_triangles
    body_entries = {"beam": gmsh_body(beam_mesh), "plate": gmsh_body(plate_mesh, "0, 0.41"),
                    "weight": gmsh_body(weight_mesh, "0, 0.461"),
                    "left_support": gmsh_body(block_mesh, "-1.5, -0.05"),
                    "right_support": gmsh_body(block_mesh, "1.5, -0.05"),
                    "left_hold": gmsh_body(block_mesh, "-1.5, 0.41"),
                    "right_hold": gmsh_body(block_mesh, "1.5, 0.41")}
    if args.structured_steel:
        n_triangles = beam_triangles
        for body, lower_left, upper_right, size in RECTANGLES[1:]:
            body_entries[body], count = rectangle_body(lower_left, upper_right, size)
            n_triangles += count
    mesh_comment = ("# Meshes: Gmsh, unstructured (Delaunay) and mirror-symmetric about midspan, so that cracks\n"
                    "# have no preferred direction or side (the .geo recipes beside the .msh files); element size\n"
                    f"# {1e3 * h:g} mm ({format(n_triangles, ',').replace(',', ' ')} triangles; the drop-weight "
                    f"{2e3 * h:g} mm).\n")
    if args.structured_steel:
        mesh_comment += "# The steel bodies: generated rectangles (--structured-steel).\n"
# l_cr of the adjacent-crack reduction (paper eqs. 12-13). The stirrups: the member's crack
# spacing, fib MC 2010 7.6.4 (2/3) 2 (c + phi / (4 x 1.8 rho_s,ef)) with c = 38 mm, phi = 29.9
# mm, rho_s,ef = 1400 / (250 x 2.5 x 53), 0.18 m: they cross isolated diagonal cracks (alpha = 1;
# with h / 2 a stirrup ruptures at a 0.24 mm crack, doc/mesh_convergence.md). The bottom and top
# bars: the paper's h / 2 (0), since the model opens nearly every crossing of a chord; with
# 0.18 m there each crossing pulls out as an isolated crack and the static beam does not reach
# its flexural capacity (doc/validation_impact.md, "Session 21"). --chord-crack-spacing sets it.
CRACK_SPACING = 0.18
spacing = specimen["stirrup_spacing"]
# stirrups symmetric about midspan, none on it (s/2 + k s), at least 110 mm from the ends
per_side = int((2.44 - 0.11 - spacing / 2) / spacing + 1e-9) + 1
first_stirrup = round(-(spacing / 2 + (per_side - 1) * spacing), 6)
if aggregate_size > 0:
    interlock_comment = ("aggregate interlock across broken joints (not in\n"
                         "# the paper: doc/theory/concrete_joint.md section 12), largest aggregate "
                         f"{1e3 * aggregate_size:g} mm assumed.")
    interlock_entries = f"  set Aggregate interlock     = true\n  set Aggregate size          = {aggregate_size:g}\n"
else:
    interlock_comment = "no aggregate interlock (the paper's model)."
    interlock_entries = "  set Aggregate interlock     = false\n"

measured = MEASURED[name]
# How the supports and hold-downs are held (Body/Bearing): the test rig had a pin and a
# roller under the beam and hold-down yokes over it (shared/data/saatci2009/common_inputs.csv)
if args.supports == "as-built":
    supports_comment = ("100 mm wide elastic steel blocks held as the test rig's\n# bearings: a pin "
                        "under the left support, a roller under the right one, rollers at\n# the "
                        "hold-downs' tops (stiff yokes, no pre-tension assumed)")
    bearings = {"left_support": ("pin", "-1.5, -0.05"), "right_support": ("roller", "1.5, -0.05"),
                "left_hold": ("roller", "-1.5, 0.46"), "right_hold": ("roller", "1.5, 0.46")}
    bearing_entries = {body: f"  set Bearing       = {kind}\n  set Bearing point = {point}\n"
                       for body, (kind, point) in bearings.items()}
else:
    supports_comment = "fixed 100 mm wide steel blocks"
    bearing_entries = {body: "" for body in ("left_support", "right_support", "left_hold", "right_hold")}
E_c_GPa = concrete["E_c"] / 1e9
f_c_MPa, f_t_MPa = concrete["f_c"] / 1e6, specimen["f_t"] / 1e6
c_MPa = 2 * f_t_MPa
G_f = concrete["G_f"]
G_II = 10 * G_f
n_stirrups = 2 * per_side
chord_crack_spacing = CRACK_SPACING if args.bond_zones else args.chord_crack_spacing
chord_comment = (f"of the bottom and top bars {chord_crack_spacing:g} m" if chord_crack_spacing else
                 "of the bottom and top bars the paper's h / 2\n# (doc/validation_impact.md, \"Session 21\")")
bar_comment = ("every bar on its own nodes with bond-slip (fib MC 2010 bond law,\n# doc/theory/bonded_bars.md)" if args.bond_slip else
               "crack spacing of the stirrups 0.18 m (fib MC 2010,\n# doc/theory/reinforcement.md 2.5), " + chord_comment)
bars = bar_sections(-2.41, 2.41, 0.0125, first_stirrup, n_stirrups, spacing, crack_spacing=chord_crack_spacing,
                    stirrup_crack_spacing=CRACK_SPACING, bond_zones=args.bond_zones)
if args.bond_slip:
    bars = re.sub(r"  set (Strain probe|Crack spacing|Pull-out zone) *= [^\n]*\n", "", bars + "\n").rstrip("\n")
    bars = re.sub(r"(subsection Bar [a-z]+\n)", r"\1  set Bond model   = bond-slip\n", bars)
bar_names = "bottom, top, stirrups"
stirrups_comment = ""
if args.no_stirrups:  # the stirrups' bar line (with its comment) left out
    bars = "\n\n".join(b for b in bars.split("\n\n") if "subsection Bar stirrups" not in b)
    bar_names = "bottom, top"
    stirrups_comment = "# No stirrups (the bar line removed: --no-stirrups).\n"

scene = f"""# Toronto drop-weight test {name} (Saatci & Vecchio 2009), first impact: a 211 kg
# drop-weight at 8.0 m/s on a 300 x 50 mm steel plate at midspan of a 4.88 m beam
# (250 x 410 mm) on supports 3.0 m apart with hold-downs above them. Plane stress,
# thickness = beam width. Data: ../shared/data/saatci2009 (confidence noted there).
{stirrups_comment}# Modelling choices this file makes (not test data): the drop-weight is a 300 x 200 mm
# steel block of the given mass, starting 1 mm above the plate; supports and
# hold-downs are {supports_comment}; friction 0.3 at every contact;
# E_c = 2 f_c / eps_0; G_f = 73 f_c^0.18 (fib MC 2010); c = 2 f_t; viscous damping 1.72e5 Pa s
# on every mesh (critical in the highest mode of the 25 mm mesh's mean triangle: it damps the
# mesh-scale ringing; doc/damping.md);
# eps_sh, eps_u of the steels assumed; {bar_comment};
# {interlock_comment}
{mesh_comment}{measured}set Name        = {scene_name}
set Materials   = concrete, steel
set Bodies      = beam, plate, weight, left_support, right_support, left_hold, right_hold
set Probes      = midspan_deflection
set Steels      = longitudinal, stirrup
set Bars        = {bar_names}

subsection Model
  set Plane model = plane stress
  set Thickness   = 0.25
  set Gravity     = true
end

subsection Contact
  set Friction coefficient = 0.3
end

subsection Time
  set End time      = {end_time:g}
  set Safety factor = 0.75
end

subsection Output
  set Directory        = output/{scene_name}
  set VTU interval     = 1e-3
  set History interval = 5e-5
end

subsection Material concrete
  set Density                 = 2400
  set Young's modulus         = {E_c_GPa:.1f}e9
  set Poisson's ratio         = 0.2
  set Viscous damping         = 1.72e5
  set Fracture                = true
  set Tensile strength        = {f_t_MPa:g}e6
  set Cohesion                = {c_MPa:g}e6
  set Friction coefficient    = 0.8
  set Fracture energy mode I  = {G_f:.0f}
  set Fracture energy mode II = {G_II:.0f}
  set Strain rate effect      = true
  set Compressive strength    = {f_c_MPa:g}e6
{interlock_entries}end

subsection Material steel
  set Density         = 7850
  set Young's modulus = 200e9
  set Poisson's ratio = 0.3
end

subsection Body beam
  set Material  = concrete
{body_entries["beam"]}end

subsection Body plate
  set Material  = steel
  set Role      = impact plate
{body_entries["plate"]}end

subsection Body weight
  set Material         = steel
  set Role             = drop-weight
  set Mass             = 211
  set Initial velocity = 0; -8
{body_entries["weight"]}end

subsection Body left_support
  set Material  = steel
  set Role      = support
{bearing_entries["left_support"]}{body_entries["left_support"]}end

subsection Body right_support
  set Material  = steel
  set Role      = support
{bearing_entries["right_support"]}{body_entries["right_support"]}end

subsection Body left_hold
  set Material  = steel
  set Role      = hold-down
{bearing_entries["left_hold"]}{body_entries["left_hold"]}end

subsection Body right_hold
  set Material  = steel
  set Role      = hold-down
{bearing_entries["right_hold"]}{body_entries["right_hold"]}end

subsection Probe midspan_deflection
  set Selector  = nearest vertex
  set Point     = 0, 0
  set Quantity  = displacement
  set Component = y
end

{steel_sections()}
{bars}
"""
if args.output:
    with open(args.output, "w") as f:
        f.write(scene)
else:
    sys.stdout.write(scene)

#!/usr/bin/env python3
"""Writes the scene of a Toronto drop-weight test (Saatci & Vecchio 2009: SS1a, SS2a or SS3a),
first impact (211 kg at 8.0 m/s), as parameters/ss2a.prm does for SS2a: the whole beam on its
supports under its hold-downs, the plate, the drop-weight as a body. What differs between the
specimens (stirrup spacing, concrete) comes from ../saatci_static/specimens.py, a copy of
../../../shared/data/saatci2009/specimens.csv; the measured first-impact response from
first_impact_results.csv is quoted in the header.

usage: make_scene.py SPECIMEN [AGGREGATE_SIZE=0.01] [END_TIME=0.03] [NAME=specimen in lower case] > scene.prm
(AGGREGATE_SIZE 0: no aggregate interlock, the paper's model)
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "saatci_static"))
from specimens import SPECIMENS, bar_sections, concrete_of, steel_sections  # noqa: E402

# measured first impact (secondary transcription; ../../../shared/data/saatci2009)
MEASURED = {
    "SS1a": "# Measured (secondary): peak midspan deflection 12.1 mm, residual 0.9 mm, peak support\n# reaction 356 kN.\n",
    "SS2a": "# Measured (secondary): peak midspan deflection 10.0 mm, residual 0.5 mm, peak support\n# reaction 327 kN.\n",
    "SS3a": "# Measured (secondary): peak impact force 1421 kN (deflection and reaction not available\n# here).\n",
}

name = sys.argv[1]
specimen = SPECIMENS[name]
concrete = concrete_of(specimen)
aggregate_size = float(sys.argv[2]) if len(sys.argv) > 2 else 0.01
end_time = float(sys.argv[3]) if len(sys.argv) > 3 else 0.03
scene_name = sys.argv[4] if len(sys.argv) > 4 else name.lower()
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
E_c_GPa = concrete["E_c"] / 1e9
f_c_MPa, f_t_MPa = concrete["f_c"] / 1e6, specimen["f_t"] / 1e6
c_MPa = 2 * f_t_MPa
G_f = concrete["G_f"]
G_II = 10 * G_f
n_stirrups = 2 * per_side

sys.stdout.write(f"""# Toronto drop-weight test {name} (Saatci & Vecchio 2009), first impact: a 211 kg
# drop-weight at 8.0 m/s on a 300 x 50 mm steel plate at midspan of a 4.88 m beam
# (250 x 410 mm) on supports 3.0 m apart with hold-downs above them. Plane stress,
# thickness = beam width. Data: ../shared/data/saatci2009 (confidence noted there).
# Modelling choices this file makes (not test data): the drop-weight is a 300 x 200 mm
# steel block of the given mass, starting 1 mm above the plate; supports and
# hold-downs are fixed 100 mm wide steel blocks; friction 0.3 at every contact;
# E_c = 2 f_c / eps_0; G_f = 73 f_c^0.18 (fib MC 2010); c = 2 f_t; viscous damping 5e5 Pa s;
# eps_sh, eps_u of the steels assumed; {interlock_comment}
# Element size 25 mm (6 824 triangles).
{measured}set Name        = {scene_name}
set Materials   = concrete, steel
set Bodies      = beam, plate, weight, left_support, right_support, left_hold, right_hold
set Probes      = midspan_deflection
set Steels      = longitudinal, stirrup
set Bars        = bottom, top, stirrups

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
  set Safety factor = 0.5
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
  set Viscous damping         = 5e5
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
  set Material           = concrete
  set Lower left corner  = -2.44, 0
  set Upper right corner = 2.44, 0.41
  set Element size       = 0.025
end

subsection Body plate
  set Material           = steel
  set Role               = impact plate
  set Lower left corner  = -0.15, 0.41
  set Upper right corner = 0.15, 0.46
  set Element size       = 0.025
end

subsection Body weight
  set Material           = steel
  set Role               = drop-weight
  set Mass               = 211
  set Lower left corner  = -0.15, 0.461
  set Upper right corner = 0.15, 0.661
  set Element size       = 0.05
  set Initial velocity   = 0; -8
end

subsection Body left_support
  set Material           = steel
  set Role               = support
  set Lower left corner  = -1.55, -0.05
  set Upper right corner = -1.45, 0
  set Element size       = 0.025
end

subsection Body right_support
  set Material           = steel
  set Role               = support
  set Lower left corner  = 1.45, -0.05
  set Upper right corner = 1.55, 0
  set Element size       = 0.025
end

subsection Body left_hold
  set Material           = steel
  set Role               = hold-down
  set Lower left corner  = -1.55, 0.41
  set Upper right corner = -1.45, 0.46
  set Element size       = 0.025
end

subsection Body right_hold
  set Material           = steel
  set Role               = hold-down
  set Lower left corner  = 1.45, 0.41
  set Upper right corner = 1.55, 0.46
  set Element size       = 0.025
end

subsection Probe midspan_deflection
  set Selector  = nearest vertex
  set Point     = 0, 0
  set Quantity  = displacement
  set Component = y
end

{steel_sections()}
{bar_sections(-2.41, 2.41, 0.0125, first_stirrup, n_stirrups, spacing)}
""")

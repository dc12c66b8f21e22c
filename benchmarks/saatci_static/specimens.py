"""The three a-series Toronto beams (Saatci & Vecchio, ACI Struct. J. 106(1) 2009), as in
../../../shared/data/saatci2009/specimens.csv: stirrup spacing, concrete strength, strain
at f_c and tensile strength (paper Table 1). What the three share and both scene generators
(make_scene.py here and ../saatci_impact/make_scene.py) write: the steels and the bar
sections, below; hand_analysis.py has the section's own data."""

SPECIMENS = {
    "SS1a": {"stirrup_spacing": 0.30, "f_c": 44.7e6, "strain_at_fc": 2.36e-3, "f_t": 5.6e6},
    "SS2a": {"stirrup_spacing": 0.15, "f_c": 47.0e6, "strain_at_fc": 2.42e-3, "f_t": 6.2e6},
    "SS3a": {"stirrup_spacing": 0.10, "f_c": 46.7e6, "strain_at_fc": 2.51e-3, "f_t": 5.8e6},
}


def concrete_of(specimen):
    """Derived concrete inputs (assumptions, doc/verification_rebar.md section 3):
    E_c = 2 f_c / eps_0 and G_f = 73 f_c[MPa]^0.18 J/m^2 (fib Model Code 2010)."""
    f_c = specimen["f_c"]
    E_c = round(2 * f_c / specimen["strain_at_fc"], -8)   # to 0.1 GPa, as the scenes write it
    return {"f_c": f_c, "E_c": E_c, "G_f": round(73 * (f_c / 1e6) ** 0.18)}


def number(x):
    """A coordinate for a scene file: without the noise of float arithmetic."""
    return format(x, ".12g")


def steel_sections(stirrup_c_pl=None):
    """The two steels of the a-series (paper Table 1; eps_sh, eps_u assumed). stirrup_c_pl:
    post-yield slip coefficient of the stirrup steel, 1/MPa (None: the default)."""
    c_pl = "" if stirrup_c_pl is None else f"\n  set Post-yield slip coefficient = {stirrup_c_pl}"
    return f"""# No. 30 bars: 464 / 630 MPa, eps_y = 2.38e-3 (paper); E_s = 464 / 2.38e-3;
# eps_sh and eps_u are not reported: assumed 0.01 and 0.10.
subsection Steel longitudinal
  set Elastic modulus        = 195e9
  set Yield stress           = 464e6
  set Ultimate stress        = 630e6
  set Hardening onset strain = 0.01
  set Ultimate strain        = 0.1
end

# D6 wire: 605 / 652 MPa, eps_y = 3.18e-3 (paper); eps_sh, eps_u assumed.
subsection Steel stirrup
  set Elastic modulus        = 190e9
  set Yield stress           = 605e6
  set Ultimate stress        = 652e6
  set Hardening onset strain = 0.0035
  set Ultimate strain        = 0.05{c_pl}
end
"""


def bar_sections(x_start, x_end, strain_probe_x, first_stirrup, n_stirrups, spacing, depth=0.41,
                 cover_centroid=0.053, crack_spacing=None, bond_zones=False, stirrup_crack_spacing="same"):
    """Bars bottom and top (2 No. 30 each) from x_start to x_end, a strain probe on the bottom
    line, and n_stirrups closed D6 stirrups from first_stirrup at the given spacing; with
    crack_spacing [m], the bottom and top lines get that 'Crack spacing' (else the paper's
    h / 2), and the stirrups stirrup_crack_spacing (default: the same); with bond_zones the
    open crossings of a line with a crack spacing within l_cr / 2 of each other pull out as
    one crack ('Pull-out zone = crack spacing', doc/theory/reinforcement.md 5.9)."""
    n = number

    def l_cr_entries(value):
        text = f"\n  set Crack spacing = {n(value)}" if value else ""
        if value and bond_zones:
            text += "\n  set Pull-out zone = crack spacing"
        return text

    l_cr = l_cr_entries(crack_spacing)
    l_cr_stirrups = l_cr if stirrup_crack_spacing == "same" else l_cr_entries(stirrup_crack_spacing)
    return f"""# 2 No. 30 (700 mm^2 each) at 53 mm from the bottom and from the top face
subsection Bar bottom
  set Steel        = longitudinal
  set Start point  = {n(x_start)}, {n(cover_centroid)}
  set End point    = {n(x_end)}, {n(cover_centroid)}
  set Bars in line = 2
  set Bar diameter = 0.0299
  set Bar area     = 700e-6
  set Strain probe = {n(strain_probe_x)}, {n(cover_centroid)}{l_cr}
end

subsection Bar top
  set Steel        = longitudinal
  set Start point  = {n(x_start)}, {n(depth - cover_centroid)}
  set End point    = {n(x_end)}, {n(depth - cover_centroid)}
  set Bars in line = 2
  set Bar diameter = 0.0299
  set Bar area     = 700e-6{l_cr}
end

# closed D6 stirrups every {spacing * 1000:.0f} mm: one line per stirrup, its two legs counted
# (Bars in line = 2, 38.71 mm^2 each)
subsection Bar stirrups
  set Steel        = stirrup
  set Start point  = {n(first_stirrup)}, 0.03
  set End point    = {n(first_stirrup)}, {n(depth - 0.03)}
  set Bars in line = 2
  set Bar diameter = 0.00702
  set Bar area     = 38.71e-6
  set Copies       = {n_stirrups}
  set Copy offset  = {n(spacing)}, 0{l_cr_stirrups}
end"""

#!/usr/bin/env python3
"""The bars' crack spacing in the slowly loaded SS2a beam (doc/validation_impact.md, "A lead").

Runs tests/scenes/saatci_static/ss2a.prm (half of SS2a, 50 mm cells, the plate pushed down
at 0.1 m/s) three times: with every bar at the paper's l_cr = h / 2, with
`Crack spacing = 0.18` for every bar (the impact scenes' value before session 21), and with
0.18 for the stirrups only (the scene and the impact scenes since session 21). Prints, per run, the plate load P (2 x the plate nodes' reaction) and the
largest crack strains of the bottom bars and the stirrups at 5, 10, 11.2 and 15 mm of
deflection, the largest load, and how many bar joints of the bottom bar are open at 15 mm
(read from bars-00003.vtu, the snapshot at 0.15 s). About 2 min per run on one thread.

    /usr/bin/python3 benchmarks/saatci_static/crack_spacing.py --binary build/rc_fdem
"""
import argparse
import base64
import csv
import pathlib
import re
import shutil
import struct
import subprocess
import zlib
from concurrent.futures import ThreadPoolExecutor

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCENE = ROOT / "tests" / "scenes" / "saatci_static" / "ss2a.prm"
VARIANTS = {
    "h / 2 for every bar": (),
    "0.18 m for every bar": ("bottom", "top", "stirrups"),
    "0.18 m for the stirrups only (the scene)": ("stirrups",),
}
DEFLECTIONS_MM = (5.0, 10.0, 11.2, 15.0)


def write_variant(folder, bars):
    text = SCENE.read_text()
    text = text.replace("set Directory        = out", "set Directory        = output")
    text = text.replace("  set Crack spacing = 0.18\n", "")  # every bar at h / 2, then the variant's
    for bar in bars:
        text = text.replace(f"subsection Bar {bar}\n", f"subsection Bar {bar}\n  set Crack spacing = 0.18\n")
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "ss2a.prm").write_text(text)


def run(binary, folder):
    shutil.rmtree(folder / "output", ignore_errors=True)
    with open(folder / "run.log", "w") as log:
        subprocess.run([str(binary), "--threads", "1", "ss2a.prm"], cwd=folder, stdout=log,
                       stderr=subprocess.STDOUT, check=True)


def vtu_arrays(path):
    """The binary DataArrays of a deal.II VTU file (zlib blocks, base64), by name."""
    arrays = {}
    pattern = (r'<DataArray type="(\w+)" (?:Name="([^"]*)" )?(?:NumberOfComponents="\d+" )?'
               r'format="binary">\s*([^<]*)</DataArray>')
    kinds = {"Float32": "f", "Float64": "d", "Int32": "i", "UInt8": "B", "Int64": "q"}
    for kind, name, data in re.findall(pattern, pathlib.Path(path).read_text()):
        data = data.strip()
        n_blocks = struct.unpack("<I", base64.b64decode(data[:8] + "===")[:4])[0]
        header_chars = 4 * ((4 * (3 + n_blocks) + 2) // 3)
        raw = zlib.decompress(base64.b64decode(data[header_chars:]))
        code = kinds[kind]
        arrays[name or "points"] = struct.unpack(f"<{len(raw) // struct.calcsize(code)}{code}", raw)
    return arrays


def open_bottom_bar_joints(path):
    """Bar joints (kind 1) of the first bar line (the bottom bars) that are not bonded."""
    a = vtu_arrays(path)
    n = len(a["kind"]) // 2  # a line per item, two points each
    return sum(1 for i in range(n) if a["kind"][2 * i] == 1 and a["bar"][2 * i] == 0 and a["state"][2 * i] >= 1)


def summarise(label, folder):
    rows = list(csv.DictReader(open(folder / "output" / "history.csv")))
    deflection = [-float(r["deflection"]) * 1e3 for r in rows]
    load = [2.0 * abs(float(r["load_reaction"])) / 1e3 for r in rows]
    out = [f"| {label} |"]
    for target in DEFLECTIONS_MM:
        i = min(range(len(rows)), key=lambda k: abs(deflection[k] - target))
        out.append(f" {load[i]:.0f} kN, {float(rows[i]['bar_bottom_largest_crack_strain']):.2e} /"
                   f" {float(rows[i]['bar_stirrups_largest_crack_strain']):.2e} |")
    top = max(range(len(rows)), key=lambda k: load[k])
    out.append(f" {load[top]:.0f} kN at {deflection[top]:.1f} mm |")
    out.append(f" {open_bottom_bar_joints(folder / 'output' / 'bars-00003.vtu')} |")
    return "".join(out)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--binary", default=str(ROOT / "build" / "rc_fdem"))
    parser.add_argument("--work", default=str(ROOT / "build" / "crack_spacing_study"))
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()
    binary = pathlib.Path(args.binary).resolve()
    work = pathlib.Path(args.work)
    folders = {}
    for k, (label, bars) in enumerate(VARIANTS.items()):
        folders[label] = work / f"variant_{k}"
        write_variant(folders[label], bars)
    with ThreadPoolExecutor(args.jobs) as pool:
        list(pool.map(lambda f: run(binary, f), folders.values()))
    print("| crack spacing | " + " | ".join(f"at {d:g} mm: P, bottom / stirrup strain" for d in DEFLECTIONS_MM)
          + " | largest P | open bottom-bar joints at 15 mm |")
    print("|---" * (len(DEFLECTIONS_MM) + 3) + "|")
    for label, folder in folders.items():
        print(summarise(label, folder))


if __name__ == "__main__":
    main()

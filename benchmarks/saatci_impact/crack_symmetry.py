#!/usr/bin/env python3
"""Is the crack pattern of a Toronto drop-weight run symmetric about midspan (x = 0)?

usage: crack_symmetry.py OUT_DIR [--time T] [--map] [--svg FILE]
  OUT_DIR  a run's output folder (breaks.csv, joints.pvd and its joints-*.vtu), or the
           .partial folder of a run still going (no breaks.csv yet)
  --time   use the joints VTU nearest to T seconds (default: the last one) and the joints
           broken by its time
  --map    also print a text map of the broken joints over the beam
  --svg    also draw the broken joints (positions of the VTU) into FILE

Prints, left and right of midspan:
- broken joints per region along the beam (breaks.csv: position at breaking; without it
  the midpoints of the broken joints in the VTU);
- from the joints VTU (broken joints, state 2, as line cells at their position then):
  how many broken joints lean one way or the other. A joint is "/" when its line rises to
  the right (angle 15-75 degrees from horizontal) and "\\" when it falls to the right
  (105-165 degrees); steeper or flatter ones are counted as vertical or horizontal.
  The lean of a side is the length-weighted mean of sin(2 angle) over its broken joints:
  +1 if all rise to the right at 45 degrees ("/"), -1 if all fall ("\\"), 0 for vertical or
  horizontal joints or as many of each. On a symmetric pattern the two sides' leans are
  opposite and their counts match with "/" and "\\" exchanged.
The beam is the body whose joints fill y in [0, 0.41]; joints of x within 1 mm of 0 are
counted as on the midspan line.
"""
import argparse
import base64
import csv
import math
import os
import re
import struct
import sys
import zlib

MIDLINE = 1e-3            # m: joints this close to x = 0 are on the midspan line
REGIONS = [(0.0, 0.15, "under the plate (|x| < 0.15 m)"),
           (0.15, 0.75, "0.15-0.75 m"),
           (0.75, 1.45, "0.75-1.45 m (to the support)"),
           (1.45, 1.55, "over the support"),
           (1.55, 2.44, "overhang")]


def read_breaks(out_dir, until):
    """(x, y, mode) of the joints broken up to time until, or None without breaks.csv."""
    file = os.path.join(out_dir, "breaks.csv")
    if not os.path.exists(file):
        return None
    with open(file) as f:
        return [(float(r["x_m"]), float(r["y_m"]), r["mode"]) for r in csv.DictReader(f)
                if float(r["time_s"]) <= until]


def joints_vtu_at(out_dir, time=None):
    """(time, file) of the record of joints.pvd nearest to time (None: the last)."""
    pvd = open(os.path.join(out_dir, "joints.pvd")).read()
    records = [(float(t), f) for t, f in re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', pvd)]
    if not records:
        raise SystemExit(f"crack_symmetry.py: no record in {out_dir}/joints.pvd")
    chosen = records[-1] if time is None else min(records, key=lambda r: abs(r[0] - time))
    return chosen[0], os.path.join(out_dir, chosen[1])


def decode_data_array(text, kind, header_type):
    """A VTU DataArray in deal.II's format="binary": base64 text, plain or zlib-compressed
    (one block: header [1, size, size, compressed size] then the data)."""
    text = text.strip()
    header_format = "<I" if header_type == "UInt32" else "<Q"
    word = struct.calcsize(header_format)
    value_format = {"Float32": "f", "Float64": "d", "Int32": "i", "UInt8": "B", "Int64": "q",
                    "UInt32": "I", "UInt64": "Q"}[kind]
    header_chars = 4 * math.ceil(4 * word / 3)
    header = base64.b64decode(text[:header_chars])
    n_blocks = struct.unpack_from(header_format, header, 0)[0]
    if len(header) >= 4 * word and n_blocks >= 1:
        # compressed: read the full header (3 + n_blocks words)
        full_chars = 4 * math.ceil((3 + n_blocks) * word / 3)
        header = base64.b64decode(text[:full_chars])
        sizes = [struct.unpack_from(header_format, header, (3 + b) * word)[0] for b in range(n_blocks)]
        data = base64.b64decode(text[full_chars:])
        raw, offset = b"", 0
        for size in sizes:
            raw += zlib.decompress(data[offset:offset + size])
            offset += size
    else:
        raw = base64.b64decode(text)[word:]
    n = len(raw) // struct.calcsize(value_format)
    return list(struct.unpack("<" + value_format * n, raw[:n * struct.calcsize(value_format)]))


def read_broken_lines(vtu_file):
    """The broken joints (state 2) of a joints VTU as ((x0, y0), (x1, y1)) lines."""
    text = open(vtu_file).read()
    header_type = (re.search(r'header_type="(\w+)"', text) or [None, "UInt32"])[1]
    compressed = "compressor=" in text

    def values(match):
        tag, body = match.group(1), match.group(2)
        kind = re.search(r'type="(\w+)"', tag).group(1)
        if 'format="ascii"' in tag:
            return [float(v) for v in body.split()]
        if compressed:
            return decode_data_array(body, kind, header_type)
        raw = base64.b64decode(body.strip())[4 if header_type == "UInt32" else 8:]
        fmt = {"Float32": "f", "Float64": "d", "Int32": "i", "UInt8": "B", "Int64": "q"}[kind]
        return list(struct.unpack("<" + fmt * (len(raw) // struct.calcsize(fmt)), raw))

    def array(name):
        m = re.search(r'<DataArray([^>]*Name="%s"[^>]*)>(.*?)</DataArray>' % name, text, re.S)
        if m is None:
            raise SystemExit(f"crack_symmetry.py: no array {name} in {vtu_file}")
        return values(m)

    xyz = values(re.search(r"<Points>\s*<DataArray([^>]*)>(.*?)</DataArray>", text, re.S))
    points = [(xyz[3 * i], xyz[3 * i + 1]) for i in range(len(xyz) // 3)]
    state = array("state")
    cells = array("connectivity")
    # deal.II writes each line patch with its own two points; state is per point
    lines = []
    for c in range(len(cells) // 2):
        a, b = int(cells[2 * c]), int(cells[2 * c + 1])
        if state[a] > 1.5:
            lines.append((points[a], points[b]))
    return lines


def side_of(x):
    return "mid" if abs(x) < MIDLINE else ("left" if x < 0 else "right")


def lean(line):
    """'/', '\\', '|' or '-' for a joint line, and its angle in degrees in [0, 180)."""
    (x0, y0), (x1, y1) = line
    angle = math.degrees(math.atan2(y1 - y0, x1 - x0)) % 180.0
    if 15 <= angle <= 75:
        return "/", angle
    if 105 <= angle <= 165:
        return "\\", angle
    return ("|" if 75 < angle < 105 else "-"), angle


def lean_index(lines):
    """Length-weighted mean of sin(2 angle): +1 all "/", -1 all "\\" (at 45 degrees)."""
    total = weighted = 0.0
    for (x0, y0), (x1, y1) in lines:
        dx, dy = x1 - x0, y1 - y0
        length = math.hypot(dx, dy)
        # sin(2 a) = 2 dx dy / L^2: the same for either orientation of the line
        weighted += 2 * dx * dy / length if length > 0 else 0.0
        total += length
    return weighted / total if total > 0 else float("nan")


def text_map(breaks, width=98, height=9, x_range=(-2.44, 2.44), y_range=(0.0, 0.41)):
    """Broken joints per cell of a width x height grid over the beam, as digits (9: 9 or more)."""
    grid = [[0] * width for _ in range(height)]
    for x, y, _ in breaks:
        i = min(width - 1, max(0, int((x - x_range[0]) / (x_range[1] - x_range[0]) * width)))
        j = min(height - 1, max(0, int((y - y_range[0]) / (y_range[1] - y_range[0]) * height)))
        grid[j][i] += 1
    rows = ["".join("." if n == 0 else str(min(n, 9)) for n in row) for row in reversed(grid)]
    mid = width // 2
    ruler = " " * mid + "|" + " " * (width - mid - 1)
    return "\n".join(rows + [ruler + "  (| midspan; one column = %.0f mm)" %
                             (1e3 * (x_range[1] - x_range[0]) / width)])


def write_svg(file, lines, x_range=(-2.5, 2.5), y_range=(-0.1, 0.5), scale=400):
    w, h = (x_range[1] - x_range[0]) * scale, (y_range[1] - y_range[0]) * scale
    def px(p):
        return (p[0] - x_range[0]) * scale, (y_range[1] - p[1]) * scale
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w:.0f}" height="{h:.0f}">',
           f'<rect x="{px((-2.44, 0.41))[0]:.1f}" y="{px((-2.44, 0.41))[1]:.1f}" width="{4.88 * scale:.1f}" '
           f'height="{0.41 * scale:.1f}" fill="none" stroke="#999"/>',
           f'<line x1="{px((0, -0.05))[0]:.1f}" y1="{px((0, -0.05))[1]:.1f}" x2="{px((0, 0.46))[0]:.1f}" '
           f'y2="{px((0, 0.46))[1]:.1f}" stroke="#ccc" stroke-dasharray="4"/>']
    for a, b in lines:
        (x0, y0), (x1, y1) = px(a), px(b)
        out.append(f'<line x1="{x0:.1f}" y1="{y0:.1f}" x2="{x1:.1f}" y2="{y1:.1f}" stroke="black" stroke-width="1.5"/>')
    out.append("</svg>")
    open(file, "w").write("\n".join(out) + "\n")


def main():
    arguments = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    arguments.add_argument("out_dir")
    arguments.add_argument("--time", type=float)
    arguments.add_argument("--map", action="store_true")
    arguments.add_argument("--svg")
    args = arguments.parse_args()

    time, vtu = joints_vtu_at(args.out_dir, args.time)
    # only the beam fractures; keep to its depth (and the joints' positions near it)
    lines = [l for l in read_broken_lines(vtu) if -0.05 <= 0.5 * (l[0][1] + l[1][1]) <= 0.46]
    breaks = read_breaks(args.out_dir, time)
    source = "breaks.csv"
    if breaks is None:
        breaks = [(0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), "") for a, b in lines]
        source = os.path.basename(vtu)
    count = {s: 0 for s in ("left", "mid", "right")}
    for x, _, _ in breaks:
        count[side_of(x)] += 1
    print(f"{args.out_dir} at {1e3 * time:.2f} ms: {len(breaks)} broken joints ({source}): left "
          f"{count['left']}, right {count['right']}, on the midspan line {count['mid']}")
    print(f"  {'region':32s} {'left':>6s} {'right':>6s}")
    for lo, hi, label in REGIONS:
        n = {s: sum(1 for x, _, _ in breaks if side_of(x) == s and lo <= abs(x) < hi)
             for s in ("left", "right")}
        print(f"  {label:32s} {n['left']:6d} {n['right']:6d}")

    print(f"  inclination of the broken joints in {os.path.basename(vtu)} ({len(lines)} lines):")
    kinds = ("/", "\\", "|", "-")
    print("  " + " " * 6 + "".join(f" {k:>5s}" for k in kinds) + "  lean (+1 all /, -1 all \\)")
    for side in ("left", "right"):
        mine = [l for l in lines if side_of(0.5 * (l[0][0] + l[1][0])) == side]
        n = {k: 0 for k in "/\\|-"}
        for l in mine:
            n[lean(l)[0]] += 1
        # in the shear spans only (0.15 < |x| < 1.45), where the diagonal cracks are
        span = [l for l in mine if 0.15 <= abs(0.5 * (l[0][0] + l[1][0])) < 1.45]
        print(f"  {side:6s}" + "".join(f" {n[k]:5d}" for k in kinds) +
              f"  all {lean_index(mine):+.2f}, shear span 0.15-1.45 m {lean_index(span):+.2f}")
    if args.map:
        print(text_map(breaks))
    if args.svg:
        write_svg(args.svg, lines)


if __name__ == "__main__":
    sys.exit(main())

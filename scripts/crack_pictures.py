#!/usr/bin/python3
"""Crack pictures of an rc_fdem run (doc/output.md).

usage: crack_pictures.py RUN_FOLDER [--magnification F] [--deflection-probe NAME]
                         [--drop-weight NAME]

Writes into RUN_FOLDER/pictures/ (which it creates, with its own marker file):
  crack_pattern.png, or crack_pattern_impact_<k>.png per impact of a sequence:
      the deformed model at the end of the run (of impact k), the broken joints
      coloured by their mode of failure, the bars coloured by their state;
  deflection_and_force.png: midspan deflection and impact force against time, one
      panel per impact.
It reads the run's VTU files (deal.II's XML, ASCII or base64, zlib-compressed or not),
history.csv and summary.json with the standard library and numpy; no VTK, no ParaView.

It writes nothing but pictures/ and the files in it, and never replaces a file it did
not write: a pictures/ folder without its marker, or holding files not listed there, is
refused. Exit status: 0 done, 1 the pictures could not be made, 2 refused (not a run
folder, bad arguments), 3 matplotlib (or numpy) is missing.
"""

import argparse
import base64
import json
import math
import os
import sys
import xml.etree.ElementTree as ET
import zlib

EXIT_FAILED, EXIT_REFUSED, EXIT_NO_MATPLOTLIB = 1, 2, 3

np = plt = LineCollection = PolyCollection = Line2D = None  # loaded by load_plotting()


def load_plotting():
    """numpy and matplotlib, imported once the folder is known to be a run folder."""
    global np, plt, LineCollection, PolyCollection, Line2D
    try:
        import numpy
        import matplotlib

        matplotlib.use("Agg")  # no display needed
        import matplotlib.pyplot
        from matplotlib import collections, lines
    except ImportError as missing:
        print(f"crack_pictures: {missing}: install python3-matplotlib (Debian) to make the pictures",
              file=sys.stderr)
        sys.exit(EXIT_NO_MATPLOTLIB)
    np, plt = numpy, matplotlib.pyplot
    LineCollection, PolyCollection, Line2D = collections.LineCollection, collections.PolyCollection, lines.Line2D


RUN_MARKER = ".rc_fdem-output"  # the marker rc_fdem puts into every folder it writes
MARKER_HEAD = "rc_fdem output folder"  # what a marker of ours starts with
PICTURES = "pictures"

# joints.vtu 'mode' (JointDamageMode): 0 intact, 1 tension, 2 shear, 3 mixed;
# 'state': 0 intact, 1 softening, 2 broken
CRACK_COLOURS = {1: ("tension (mode I)", "#d62728"), 2: ("shear (mode II)", "#1f77b4"),
                 3: ("mixed mode", "#ff7f0e")}
# bars.vtu 'state' of a bar element (kind 0): 0 elastic, 1 yielded, 2 ruptured
BAR_COLOURS = {0: ("bar, elastic", "#2e7d32"), 1: ("bar, yielded", "#9c27b0"),
               2: ("bar, ruptured", "#000000")}
BODY_GREYS = ["#d9d9d9", "#b0b0b0", "#c8c8c8", "#a0a0a0", "#bcbcbc", "#909090", "#cfcfcf"]


class Refused(Exception):
    """The folder or the arguments are not what the script works on."""


# ------------------------------------------------------------------ reading the run
def read_pvd(path):
    """(time, file) of each data set of a PVD index, in time order."""
    root = ET.parse(path).getroot()
    records = [(float(d.get("timestep")), d.get("file")) for d in root.iter("DataSet")]
    return sorted(records, key=lambda r: r[0])


NUMPY_TYPES = {"Float32": "<f4", "Float64": "<f8", "Int8": "<i1", "UInt8": "<u1", "Int16": "<i2",
               "UInt16": "<u2", "Int32": "<i4", "UInt32": "<u4", "Int64": "<i8", "UInt64": "<u8"}


def b64_length(n_bytes):
    """Characters of the base64 text of n_bytes bytes (with padding)."""
    return 4 * ((n_bytes + 2) // 3)


def decode_binary(text, dtype, header_dtype, compressed):
    """A base64 DataArray: a header of sizes, then the data (zlib blocks if compressed).

    deal.II encodes the header and the data as two base64 texts one after the other;
    other writers encode them as one. Both are read."""
    text = "".join(text.split())
    hsize = np.dtype(header_dtype).itemsize
    if not compressed:
        raw = base64.b64decode(text)
        n = int(np.frombuffer(raw[:hsize], header_dtype)[0])
        if len(raw) >= hsize + n:
            return np.frombuffer(raw[hsize:hsize + n], dtype)
        head = b64_length(hsize)  # header encoded on its own
        n = int(np.frombuffer(base64.b64decode(text[:head]), header_dtype)[0])
        return np.frombuffer(base64.b64decode(text[head:])[:n], dtype)
    # compressed: [n_blocks, block size, last block size, compressed size of each block]
    first = base64.b64decode(text[:b64_length(hsize)])
    n_blocks = int(np.frombuffer(first[:hsize], header_dtype)[0])
    head_bytes = (3 + n_blocks) * hsize
    separate = b64_length(head_bytes)
    header = np.frombuffer(base64.b64decode(text[:separate])[:head_bytes], header_dtype)
    if text[separate - 1] == "=" or head_bytes % 3 == 0:
        body = base64.b64decode(text[separate:])
    else:  # one base64 text for header and data
        body = base64.b64decode(text)[head_bytes:]
    sizes = [int(s) for s in header[3:3 + n_blocks]]
    chunks, at = [], 0
    for s in sizes:
        chunks.append(zlib.decompress(body[at:at + s]))
        at += s
    return np.frombuffer(b"".join(chunks), dtype)


def read_vtu(path):
    """Points (n x 2), cells (list of index arrays by VTK type) and point data of a VTU file."""
    root = ET.parse(path).getroot()
    if root.get("type") != "UnstructuredGrid":
        raise ValueError(f"{path}: not a VTK UnstructuredGrid file")
    if root.get("byte_order", root.get("ByteOrder", "LittleEndian")) != "LittleEndian":
        raise ValueError(f"{path}: big-endian VTU files are not read")
    compressed = root.get("compressor") is not None
    header_dtype = NUMPY_TYPES[root.get("header_type", "UInt32")]
    if any(a.get("format") == "appended" for a in root.iter("DataArray")):
        raise ValueError(f"{path}: appended VTU data is not read")

    def values(array):
        dtype = NUMPY_TYPES[array.get("type")]
        text = array.text or ""
        if array.get("format") == "ascii":
            data = np.array(text.split(), dtype=dtype)
        else:
            data = decode_binary(text, dtype, header_dtype, compressed)
        n = int(array.get("NumberOfComponents", "1"))
        return data.reshape(-1, n) if n > 1 else data

    piece = root.find("UnstructuredGrid/Piece")
    points = values(piece.find("Points/DataArray"))[:, :2].astype(float)
    cells = {a.get("Name"): values(a) for a in piece.find("Cells").iter("DataArray")}
    data = {}
    point_data = piece.find("PointData")
    if point_data is not None:
        for a in point_data.iter("DataArray"):
            data[a.get("Name")] = values(a).astype(float)
    offsets = cells["offsets"].astype(int)
    starts = np.concatenate(([0], offsets[:-1]))
    return {"points": points, "connectivity": cells["connectivity"].astype(int), "starts": starts,
            "ends": offsets, "types": cells["types"].astype(int), "data": data}


def cells_of_type(vtu, vtk_type, n_vertices):
    """Vertex indices (n x n_vertices) of the cells of one VTK type, and their cell numbers."""
    which = np.nonzero((vtu["types"] == vtk_type) & (vtu["ends"] - vtu["starts"] == n_vertices))[0]
    index = vtu["starts"][which][:, None] + np.arange(n_vertices)[None, :]
    return vtu["connectivity"][index], which


def read_history(path):
    """history.csv as a dict of column name -> numpy array."""
    with open(path) as f:
        header = f.readline().strip().split(",")
        rows = [line.split(",") for line in f if line.strip()]
    table = np.array(rows, dtype=float) if rows else np.zeros((0, len(header)))
    return {name: table[:, i] for i, name in enumerate(header)}


def read_scene_entries(path):
    """The 'Section/Entry' = value pairs of a scene file (includes followed when present)."""
    entries, stack = {}, []

    def read(file, depth):
        if depth > 8 or not os.path.isfile(file):
            return
        with open(file, errors="replace") as f:
            for line in f:
                line = line.split("#", 1)[0].strip()
                words = line.split(None, 1)
                if not words:
                    continue
                if words[0] == "subsection" and len(words) == 2:
                    stack.append(words[1].strip())
                elif words[0] == "end":
                    if stack:
                        stack.pop()
                elif words[0] == "set" and len(words) == 2 and "=" in words[1]:
                    name, value = words[1].split("=", 1)
                    entries["/".join(stack + [name.strip()])] = value.strip()
                elif words[0] == "include" and len(words) == 2:
                    read(os.path.join(os.path.dirname(file), words[1].strip()), depth + 1)

    read(path, 0)
    return entries


def column_name(name):
    """A body name as history.csv spells it in its contact columns."""
    return name.replace(" ", "_").replace(",", "_").replace("\t", "_")


# ------------------------------------------------------------------ the run folder
def check_run_folder(folder):
    """Refuses (Refused) a folder that is not the output folder of an rc_fdem run."""
    if not os.path.isdir(folder) or os.path.islink(folder):
        raise Refused(f"'{folder}' is not a folder")
    marker = os.path.join(folder, RUN_MARKER)
    try:
        with open(marker) as f:
            ours = f.readline().startswith(MARKER_HEAD)
    except OSError:
        ours = False
    if not ours:
        raise Refused(f"'{folder}' is not an output folder of rc_fdem (it holds no {RUN_MARKER} "
                      "marker of rc_fdem)")
    for needed in ("summary.json", "history.csv", "triangles.pvd"):
        if not os.path.isfile(os.path.join(folder, needed)):
            raise Refused(f"'{folder}' holds no {needed}: not the output folder of a run")


def read_listed(marker_path):
    """The files a pictures/ marker of ours lists; None if it is not one of ours."""
    try:
        with open(marker_path) as f:
            lines = f.read().splitlines()
    except OSError:
        return None
    if not lines or not lines[0].startswith(MARKER_HEAD) or "files:" not in lines:
        return None
    return {l for l in lines[lines.index("files:") + 1:] if l}


def write_marker(folder, files):
    with open(os.path.join(folder, RUN_MARKER), "w") as f:
        f.write(f"{MARKER_HEAD} (crack pictures of scripts/crack_pictures.py): it wrote the "
                "files listed below and may replace them; add no files of your own to it\n"
                "files:\n")
        for name in sorted(files):
            f.write(name + "\n")


def open_pictures_folder(folder, names):
    """Creates RUN/pictures, or takes over one of ours; returns its path and the files it
    listed before (refuses a folder that is not ours or holds files not listed)."""
    pictures = os.path.join(folder, PICTURES)
    if os.path.lexists(pictures):
        if os.path.islink(pictures) or not os.path.isdir(pictures):
            raise Refused(f"'{pictures}' is in the way and was not written by this script")
        listed = read_listed(os.path.join(pictures, RUN_MARKER))
        if listed is None:
            raise Refused(f"'{pictures}' is a folder this script did not write (no {RUN_MARKER} "
                          "marker of its own); it is left as it is")
        for entry in os.listdir(pictures):
            path = os.path.join(pictures, entry)
            if entry != RUN_MARKER and (entry not in listed or not os.path.isfile(path)
                                        or os.path.islink(path)):
                raise Refused(f"'{pictures}' holds '{entry}', which this script did not write; "
                              "it is left as it is: move it away")
    else:
        os.mkdir(pictures)
        listed = set()
    # listed before the files exist: a folder left half-written stays recognisably ours
    write_marker(pictures, listed | set(names))
    return pictures, listed


# ------------------------------------------------------------------ what to draw
def snapshot_at(records, time):
    """The record of a PVD index nearest to `time`."""
    return min(records, key=lambda r: abs(r[0] - time))


def impacts_of(summary, triangle_records):
    """One entry per picture: (label, stage number or None, start time, end time)."""
    stages = summary.get("stages") or []
    if stages:
        return [(f"impact {s['stage']} ({s['drop_mass_kg']:g} kg)", s["stage"], s["start_time_s"],
                 s["end_time_s"]) for s in stages]
    end = triangle_records[-1][0]
    return [("the run", None, 0.0, end)]


def magnified(points, vertex_points, vertex_displacement, factor):
    """Current positions `points` moved by (factor - 1) x the displacement of the nearest
    triangle vertex, so that joints and bars sit on the magnified triangles."""
    if factor == 1.0 or len(points) == 0:
        return points
    lo = vertex_points.min(axis=0)
    span = np.ptp(vertex_points, axis=0).max()
    cell = max(span / max(1.0, math.sqrt(len(vertex_points))), 1e-12)
    keys = np.floor((vertex_points - lo) / cell).astype(np.int64)
    grid = {}
    for i, (kx, ky) in enumerate(keys):
        grid.setdefault((kx, ky), []).append(i)
    out = points.copy()
    query = np.floor((points - lo) / cell).astype(np.int64)
    for q, (kx, ky) in enumerate(query):
        near = []
        for ring in range(0, 4):  # widen until a vertex is found
            for dx in range(-ring, ring + 1):
                for dy in range(-ring, ring + 1):
                    if max(abs(dx), abs(dy)) == ring:
                        near.extend(grid.get((kx + dx, ky + dy), ()))
            if near:
                break
        if near:
            near = np.array(near)
            distance = np.sqrt(((vertex_points[near] - points[q]) ** 2).sum(axis=1))
            # a joint's end lies between the corners of the triangles on both sides: the
            # mean of the corners about as near as the nearest one
            both_sides = near[distance <= 1.5 * distance.min() + 1e-9 * span]
            out[q] = points[q] + (factor - 1.0) * vertex_displacement[both_sides].mean(axis=0)
    return out


def draw_crack_picture(path, folder, title, triangle_file, joint_file, bar_file, factor):
    """The deformed model with the broken joints by mode and the bars by state; returns
    the number of broken joints drawn."""
    tri = read_vtu(os.path.join(folder, triangle_file))
    corners, _ = cells_of_type(tri, 5, 3)  # VTK_TRIANGLE
    reference = tri["points"]
    displacement = tri["data"].get("displacement", np.zeros((len(reference), 3)))[:, :2]
    current = reference + displacement
    polygons = (reference + factor * displacement)[corners]
    body = tri["data"].get("body", np.zeros(len(reference)))[corners[:, 0]].astype(int)
    layers, handles, n_broken = [], [], 0  # (collection) and legend entries
    layers.append(PolyCollection(polygons, facecolors=[BODY_GREYS[b % len(BODY_GREYS)] for b in body],
                                 edgecolors="none", linewidths=0, zorder=1))
    view = polygons.reshape(-1, 2)  # the bodies that crack, else all
    if joint_file:
        joints = read_vtu(os.path.join(folder, joint_file))
        ends, _ = cells_of_type(joints, 3, 2)  # VTK_LINE
        if len(ends):
            state, mode = joints["data"]["state"][ends[:, 0]], joints["data"]["mode"][ends[:, 0]]
            xy = magnified(joints["points"], current, displacement, factor)
            view = xy[ends].reshape(-1, 2)
            for code, (label, colour) in CRACK_COLOURS.items():
                broken = (state == 2) & (mode == code)
                count = int(broken.sum())
                n_broken += count
                if count:
                    layers.append(LineCollection(xy[ends[broken]], colors=colour, linewidths=1.6, zorder=3))
                handles.append(Line2D([], [], color=colour, lw=2.5, label=f"{label}: {count}"))
    if bar_file:
        bars = read_vtu(os.path.join(folder, bar_file))
        ends, _ = cells_of_type(bars, 3, 2)
        if len(ends):
            kind, state = bars["data"]["kind"][ends[:, 0]], bars["data"]["state"][ends[:, 0]]
            xy = magnified(bars["points"], current, displacement, factor)
            for code, (label, colour) in BAR_COLOURS.items():
                chosen = (kind == 0) & (state == code)
                if chosen.any():
                    layers.append(LineCollection(xy[ends[chosen]], colors=colour, linewidths=1.0, zorder=2))
                    handles.append(Line2D([], [], color=colour, lw=1.5, label=label))
    if not handles:
        handles.append(Line2D([], [], color="none", label="no concrete joints in this scene"))

    lo, hi = view.min(axis=0), view.max(axis=0)
    margin = 0.04 * max(hi - lo)
    lo, hi = lo - margin, hi + margin
    # the figure follows the model's shape: 12 in wide, the axes' height from the aspect
    left, right, top, bottom = 0.9, 0.3, 0.5, 0.95  # in
    width = 12.0
    axes_height = min(7.0, max(1.2, (width - left - right) * (hi[1] - lo[1]) / (hi[0] - lo[0])))
    height = axes_height + top + bottom
    fig = plt.figure(figsize=(width, height))
    ax = fig.add_axes([left / width, bottom / height, 1 - (left + right) / width, axes_height / height])
    for layer in layers:
        ax.add_collection(layer)
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    scale = "true scale" if factor == 1.0 else f"displacements magnified {factor:g}x"
    ax.set_title(f"{title}; {n_broken} broken joints; {scale}")
    fig.legend(handles=handles, loc="lower center", ncol=min(len(handles), 6), frameon=False, fontsize=9)
    fig.savefig(path, dpi=150)
    plt.close(fig)
    return n_broken


def impact_force(history, drop_weight):
    """The vertical contact force on the drop-weight from every other body [N], or None."""
    if not drop_weight:
        return None
    w = column_name(drop_weight)
    total, found = 0.0, False
    for name, column in history.items():
        if not (name.startswith("contact_force_y_") and name.endswith("_N")):
            continue
        pair = name[len("contact_force_y_"):-len("_N")]
        if pair.endswith("_on_" + w):  # the force on the weight
            total, found = total + column, True
        elif pair.startswith(w + "_on_"):  # the force by the weight: its reaction is on it
            total, found = total - column, True
    return total if found else None


def draw_time_curves(path, history, impacts, deflection_probe, drop_weight, stages):
    """Midspan deflection and impact force against time, one panel per impact; a
    sequence's panels name the peaks of summary.json (taken every step, while the curves
    are sampled at the history rows)."""
    time = history["time_s"]
    deflection = history.get(deflection_probe) if deflection_probe else None
    force = impact_force(history, drop_weight)
    fig, axes = plt.subplots(len(impacts), 1, figsize=(9, 3.2 * len(impacts)), squeeze=False)
    for (label, stage, start, end), ax in zip(impacts, axes[:, 0]):
        if stage is not None and "stage" in history:
            rows = history["stage"] == stage
        else:
            rows = (time >= start) & (time <= end)
        t = 1e3 * (time[rows] - start)
        lines = []
        if deflection is not None:
            lines += ax.plot(t, -1e3 * deflection[rows], color="#1f77b4",
                             label=f"midspan deflection ('{deflection_probe}', down +)")
        ax.set_ylabel("midspan deflection [mm]")
        right = ax.twinx()
        if force is not None:
            lines += right.plot(t, 1e-3 * force[rows], color="#d62728",
                                label=f"impact force (contact on '{drop_weight}')")
        right.set_ylabel("impact force [kN]")
        ax.set_xlabel("time since the impact began [ms]" if stage is not None else "time [ms]")
        title = label[0].upper() + label[1:]
        peaks = next((st for st in stages if st.get("stage") == stage), None)
        if peaks is not None:
            title += (f": peaks (every step) {peaks['peak_midspan_displacement_mm']:.3g} mm, "
                      f"{peaks['peak_impact_force_kN']:.4g} kN")
            if "peak_impact_force_load_cell_kN" in peaks:
                title += f" ({peaks['peak_impact_force_load_cell_kN']:.4g} kN over a load-cell interval)"
        ax.set_title(title, fontsize=10)
        ax.grid(True, alpha=0.3)
        if lines:
            ax.legend(handles=lines, loc="upper right", fontsize=8)
        else:
            ax.text(0.5, 0.5, "no midspan probe and no drop-weight found in history.csv",
                    transform=ax.transAxes, ha="center")
    fig.subplots_adjust(left=0.1, right=0.9, bottom=0.6 / (3.2 * len(impacts)), top=1 - 0.4 / (3.2 * len(impacts)),
                        hspace=0.45)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def guess_columns(folder, history, deflection_probe, drop_weight):
    """The midspan probe and the drop-weight, from the arguments, else from the copy of
    the scene in the run folder, else from history.csv's column names."""
    entries = read_scene_entries(os.path.join(folder, "scene.prm"))
    if not deflection_probe:
        deflection_probe = entries.get("Impact sequence/Midspan probe", "")
    if not deflection_probe:
        probes = [c for c in history if "midspan" in c and not c.startswith(("contact_", "bar_"))]
        deflection_probe = probes[0] if probes else ""
    if not drop_weight:
        for key, value in entries.items():
            if key.startswith("Body ") and key.endswith("/Role") and value == "drop-weight":
                drop_weight = key[len("Body "):-len("/Role")]
    if not drop_weight:  # a body with 'weight' in its name, if there is one
        bodies = set()
        for c in history:
            if c.startswith("contact_force_y_") and c.endswith("_N"):
                bodies.update(c[len("contact_force_y_"):-len("_N")].split("_on_"))
        weights = sorted(b for b in bodies if "weight" in b)
        drop_weight = weights[0] if len(weights) == 1 else ""
    if deflection_probe and deflection_probe not in history:
        print(f"crack_pictures: history.csv has no column '{deflection_probe}'", file=sys.stderr)
        deflection_probe = ""
    return deflection_probe, drop_weight


def main():
    parser = argparse.ArgumentParser(description="Crack pictures of an rc_fdem run folder.")
    parser.add_argument("folder", help="the output folder of a run (output/<scene>)")
    parser.add_argument("--magnification", type=float, default=1.0,
                        help="factor on the displacements in the crack pictures (default 1: true scale)")
    parser.add_argument("--deflection-probe", default="",
                        help="history.csv column of the midspan displacement probe (y, m)")
    parser.add_argument("--drop-weight", default="", help="name of the drop-weight body")
    args = parser.parse_args()
    if not (args.magnification > 0.0 and math.isfinite(args.magnification)):
        raise Refused(f"--magnification {args.magnification}: a positive factor is needed")
    folder = args.folder.rstrip("/") or "/"
    check_run_folder(folder)
    load_plotting()
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    triangle_records = read_pvd(os.path.join(folder, "triangles.pvd"))
    joint_records = read_pvd(os.path.join(folder, "joints.pvd")) \
        if os.path.isfile(os.path.join(folder, "joints.pvd")) else []
    bar_records = read_pvd(os.path.join(folder, "bars.pvd")) \
        if os.path.isfile(os.path.join(folder, "bars.pvd")) else []
    if not triangle_records:
        raise Refused(f"'{folder}/triangles.pvd' lists no snapshot")
    impacts = impacts_of(summary, triangle_records)
    sequence = impacts[0][1] is not None
    crack_names = [f"crack_pattern_impact_{stage}.png" if sequence else "crack_pattern.png"
                   for _, stage, _, _ in impacts]
    names = crack_names + ["deflection_and_force.png"]
    pictures, listed_before = open_pictures_folder(folder, names)

    history = read_history(os.path.join(folder, "history.csv"))
    probe, weight = guess_columns(folder, history, args.deflection_probe, args.drop_weight)
    for (label, stage, start, end), name in zip(impacts, crack_names):
        t, triangle_file = snapshot_at(triangle_records, end)
        if abs(t - end) > 1e-6 * max(1.0, end) + 1e-9:
            print(f"crack_pictures: no snapshot at the end of {label} (t = {end:.6g} s); "
                  f"the nearest is at {t:.6g} s", file=sys.stderr)
        joint_file = snapshot_at(joint_records, t)[1] if joint_records else None
        bar_file = snapshot_at(bar_records, t)[1] if bar_records else None
        title = f"Cracks after {label}, t = {1e3 * t:.4g} ms" if sequence else \
            f"Cracks at the end of the run, t = {1e3 * t:.4g} ms"
        n = draw_crack_picture(os.path.join(pictures, name), folder, title, triangle_file, joint_file,
                               bar_file, args.magnification)
        print(f"crack_pictures: {os.path.join(pictures, name)} ({n} broken joints)")
    draw_time_curves(os.path.join(pictures, names[-1]), history, impacts, probe, weight,
                     summary.get("stages") or [])
    print(f"crack_pictures: {os.path.join(pictures, names[-1])}")
    # files of an earlier call that this one did not make again (fewer impacts)
    for stale in listed_before - set(names):
        path = os.path.join(pictures, stale)
        if os.path.isfile(path) and not os.path.islink(path):
            os.remove(path)
    write_marker(pictures, names)


if __name__ == "__main__":
    try:
        main()
    except Refused as refused:
        print(f"crack_pictures: refused: {refused}", file=sys.stderr)
        sys.exit(EXIT_REFUSED)
    except Exception as error:  # a picture that cannot be made is reported, never hidden
        print(f"crack_pictures: failed: {type(error).__name__}: {error}", file=sys.stderr)
        sys.exit(EXIT_FAILED)

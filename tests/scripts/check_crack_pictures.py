#!/usr/bin/python3
"""Tests of the crack pictures (app.pictures.*, tests/README.md).

usage: check_crack_pictures.py MODE --rc-fdem BIN --work DIR --scenes DIR --script FILE

MODE
  crack_pattern   the restart scene (fracture, a bar, a drop-weight) run with the pictures
                  on: the PNGs exist with their sizes, the crack picture holds crack colours;
                  a second run replaces the folder (pictures/ counts as rc_fdem's); a file
                  added to pictures/ keeps the next run out (input error, nothing touched)
  sequence        three short impacts: one crack picture per impact, one panel per impact
  off             'Output/Crack pictures = false': no pictures/ folder, nothing printed
  without_python  no interpreter: the run succeeds and prints the command; a script that
                  fails: the run succeeds with a warning, its results complete
  refuse          the script refuses folders that are not run folders, and a pictures/
                  folder it did not write, and writes nothing there
Exit status 77 (ctest SKIP_RETURN_CODE): matplotlib is missing (only where it is needed).
"""

import argparse
import os
import shutil
import struct
import subprocess
import sys

SKIP = 77
CRACK_COLOURS = ["#d62728", "#1f77b4", "#ff7f0e"]  # tension, shear, mixed (crack_pictures.py)


def fail(message):
    print(f"FAIL: {message}", file=sys.stderr)
    sys.exit(1)


def check(condition, message):
    if not condition:
        fail(message)


def fresh(path):
    if os.path.lexists(path):
        shutil.rmtree(path)
    os.makedirs(path)
    return path


def copy_scene(source_dir, target_dir, replacements):
    """The scene folder's .prm files, with text replaced in each (old -> new)."""
    fresh(target_dir)
    for name in os.listdir(source_dir):
        if name.endswith(".prm"):
            with open(os.path.join(source_dir, name)) as f:
                text = f.read()
            for old, new in replacements:
                text = text.replace(old, new)
            with open(os.path.join(target_dir, name), "w") as f:
                f.write(text)


PICTURES_ON = ("set Crack pictures = false", "set Crack pictures = true")


def run(args, cwd, env=None):
    result = subprocess.run(args, cwd=cwd, capture_output=True, text=True,
                            env=dict(os.environ, **(env or {})))
    return result.returncode, result.stdout, result.stderr


def png_size(path):
    """(width, height) from a PNG's IHDR chunk."""
    with open(path, "rb") as f:
        head = f.read(24)
    check(head[:8] == b"\x89PNG\r\n\x1a\n", f"{path} is not a PNG file")
    return struct.unpack(">II", head[16:24])


def have_matplotlib():
    try:
        import matplotlib  # noqa: F401
        import numpy  # noqa: F401
        return True
    except ImportError:
        return False


def crack_pixels(path):
    """Pixels in the crack colours, above the legend (the bottom 0.6 in at 150 dpi)."""
    import matplotlib.image
    import numpy as np

    image = matplotlib.image.imread(path)[:, :, :3]
    image = image[: image.shape[0] - 90]
    count = 0
    for colour in CRACK_COLOURS:
        rgb = np.array([int(colour[i:i + 2], 16) / 255 for i in (1, 3, 5)])
        count += int((np.abs(image - rgb).max(axis=2) < 0.12).sum())
    return count


def listed_in_marker(folder):
    with open(os.path.join(folder, ".rc_fdem-output")) as f:
        lines = f.read().splitlines()
    return lines[lines.index("files:") + 1:] if "files:" in lines else []


def test_crack_pattern(a):
    if not have_matplotlib():
        print("matplotlib is missing: skipped")
        sys.exit(SKIP)
    inp, cwd = os.path.join(a.work, "input"), fresh(os.path.join(a.work, "run"))
    copy_scene(os.path.join(a.scenes, "restart"), inp, [PICTURES_ON])
    status, out, err = run([a.rc_fdem, "--threads", "2", os.path.join(inp, "scene.prm")], cwd)
    check(status == 0, f"the run failed ({status}): {err}")
    check("crack pictures in out/pictures" in out, f"no line naming the pictures:\n{out}")
    pictures = os.path.join(cwd, "out", "pictures")
    expected = ["crack_pattern.png", "deflection_and_force.png"]
    check(sorted(f for f in os.listdir(pictures) if not f.startswith(".")) == expected,
          f"pictures/ holds {os.listdir(pictures)}, not {expected}")
    check(listed_in_marker(pictures) == expected, "pictures/.rc_fdem-output does not list the PNGs")
    width, height = png_size(os.path.join(pictures, "crack_pattern.png"))
    check(width == 1800 and 300 <= height <= 1500, f"crack_pattern.png is {width} x {height}")
    size = png_size(os.path.join(pictures, "deflection_and_force.png"))
    check(size == (1080, 384), f"deflection_and_force.png is {size[0]} x {size[1]}, not 1080 x 384")
    pixels = crack_pixels(os.path.join(pictures, "crack_pattern.png"))
    print(f"crack_pattern.png: {width} x {height}, {pixels} pixels in crack colours")
    check(pixels >= 1000, f"only {pixels} pixels in the crack colours: the cracks are not drawn")
    with open(os.path.join(cwd, "out", "log.txt")) as f:
        check("crack pictures in out/pictures" in f.read(), "log.txt does not name the pictures")

    # the folder with its pictures is rc_fdem's: a second run replaces it
    status, out, err = run([a.rc_fdem, "--threads", "2", os.path.join(inp, "scene.prm")], cwd)
    check(status == 0, f"the second run into the folder failed ({status}): {err}")
    # a file of the user's in pictures/ makes the folder foreign: refused, nothing touched
    with open(os.path.join(pictures, "notes.txt"), "w") as f:
        f.write("mine\n")
    before = sorted(os.listdir(pictures))
    status, out, err = run([a.rc_fdem, "--threads", "2", os.path.join(inp, "scene.prm")], cwd)
    check(status == 1 and "notes.txt" in err, f"a run over a foreign file in pictures/: {status} {err}")
    check(sorted(os.listdir(pictures)) == before, "the refused run changed pictures/")


def test_sequence(a):
    if not have_matplotlib():
        print("matplotlib is missing: skipped")
        sys.exit(SKIP)
    inp, cwd = os.path.join(a.work, "input"), fresh(os.path.join(a.work, "run"))
    copy_scene(os.path.join(a.scenes, "impact_sequence"), inp,
               [PICTURES_ON, ("set Maximum duration      = 0.05", "set Maximum duration      = 0.002"),
                ("set End time = 0.2", "set End time = 0.01")])
    status, out, err = run([a.rc_fdem, "--threads", "2", os.path.join(inp, "scene.prm")], cwd)
    check(status == 0, f"the run failed ({status}): {err}")
    pictures = os.path.join(cwd, "out", "pictures")
    expected = [f"crack_pattern_impact_{k}.png" for k in (1, 2, 3)] + ["deflection_and_force.png"]
    check(sorted(f for f in os.listdir(pictures) if not f.startswith(".")) == expected,
          f"pictures/ holds {sorted(os.listdir(pictures))}, not {expected}")
    size = png_size(os.path.join(pictures, "deflection_and_force.png"))
    check(size == (1080, 3 * 384), f"deflection_and_force.png is {size}, not three panels (1080 x 1152)")


def test_off(a):
    inp, cwd = os.path.join(a.work, "input"), fresh(os.path.join(a.work, "run"))
    copy_scene(os.path.join(a.scenes, "bad_input"), inp, [])
    status, out, err = run([a.rc_fdem, os.path.join(inp, "valid.prm")], cwd)
    check(status == 0, f"the run failed ({status}): {err}")
    check(os.path.isfile(os.path.join(cwd, "out", "result", "summary.json")), "no results")
    check(not os.path.exists(os.path.join(cwd, "out", "result", "pictures")), "pictures/ written although off")
    check("crack pictures" not in out + err, f"the run mentions crack pictures although off:\n{out}")


def test_without_python(a):
    inp = os.path.join(a.work, "input")
    copy_scene(os.path.join(a.scenes, "bad_input"), inp, [PICTURES_ON])
    for python, expect in (("/no/such/python3", "crack pictures: no /no/such/python3"),
                           ("/bin/false", "warning: the crack pictures failed (exit status 1")):
        cwd = fresh(os.path.join(a.work, "run"))
        status, out, err = run([a.rc_fdem, os.path.join(inp, "valid.prm")], cwd, {"RC_FDEM_PYTHON": python})
        check(status == 0, f"RC_FDEM_PYTHON={python}: the run failed ({status}): {err}")
        check(expect in out, f"RC_FDEM_PYTHON={python}: no line '{expect}':\n{out}")
        check("make them with: " in out and "crack_pictures.py out/result" in out,
              f"RC_FDEM_PYTHON={python}: the command is not printed:\n{out}")
        with open(os.path.join(cwd, "out", "result", "summary.json")) as f:
            check('"status": "finished"' in f.read(), "the run's summary is not 'finished'")
        check(not os.path.exists(os.path.join(cwd, "out", "result.failed")), "a .failed folder appeared")


def tree(path):
    return sorted((os.path.relpath(os.path.join(d, f), path)) for d, _, files in os.walk(path) for f in files)


def test_refuse(a):
    work = fresh(a.work)

    def refused(folder, why):
        before = tree(folder) if os.path.isdir(folder) else None
        status, out, err = run([sys.executable, a.script, folder], work)
        check(status == 2, f"{why}: exit {status}, not 2 (refused): {out}{err}")
        check("refused" in err, f"{why}: no message: {err}")
        if before is not None:
            check(tree(folder) == before, f"{why}: the folder changed")
        print(f"{why}: {err.strip()}")

    refused(os.path.join(work, "absent"), "a folder that does not exist")
    plain = os.path.join(work, "plain")
    os.makedirs(plain)
    with open(os.path.join(plain, "summary.json"), "w") as f:
        f.write("{}\n")
    refused(plain, "a folder without the marker")
    marked = os.path.join(work, "marked")
    os.makedirs(marked)
    with open(os.path.join(marked, ".rc_fdem-output"), "w") as f:
        f.write("rc_fdem output folder: ...\nfiles:\n")
    refused(marked, "a marked folder without the run's files")

    # a real run folder whose pictures/ is not the script's
    cwd = fresh(os.path.join(work, "run"))
    inp = os.path.join(work, "input")
    copy_scene(os.path.join(a.scenes, "bad_input"), inp, [])
    status, _, err = run([a.rc_fdem, os.path.join(inp, "valid.prm")], cwd)
    check(status == 0, f"the run failed: {err}")
    pictures = os.path.join(cwd, "out", "result", "pictures")
    os.makedirs(pictures)
    with open(os.path.join(pictures, "crack_pattern.png"), "w") as f:
        f.write("the user's own picture\n")
    refused(os.path.join(cwd, "out", "result"), "a pictures/ folder the script did not write")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("mode")
    parser.add_argument("--rc-fdem", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--scenes", required=True)
    parser.add_argument("--script", required=True)
    a = parser.parse_args()
    for path in ("rc_fdem", "work", "scenes", "script"):
        setattr(a, path, os.path.abspath(getattr(a, path)))
    fresh(a.work)
    {"crack_pattern": test_crack_pattern, "sequence": test_sequence, "off": test_off,
     "without_python": test_without_python, "refuse": test_refuse}[a.mode](a)
    print(f"{a.mode}: passed")


if __name__ == "__main__":
    main()

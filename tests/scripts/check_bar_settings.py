#!/usr/bin/env python3
"""One bar parameter set for the Toronto beams (doc/validation_impact.md, "Session 21"): the
static verification scenes (tests/scenes/saatci_static/ss2a.prm, ss3a.prm) must give each bar
line the same crack-spacing entries as the shipped impact scenes (parameters/ss2a.prm,
ss3a.prm with the fragment they include), so that the static flexure tests check the bar
setting the impact scenes use.

  check_bar_settings.py SOURCE_DIR

Compares, per bar line (bottom, top, stirrups), the entries 'Crack spacing' and 'Pull-out
zone' (absent: the program's defaults, 0 and crossing), and 'Steel', 'Bar diameter', 'Bar area'
and 'Bars in line'. Exit 1 naming the scene, the bar line and the entry that differ.
Standard library only.
"""
import os
import sys

ENTRIES = {"Crack spacing": "0", "Pull-out zone": "crossing", "Steel": None, "Bar diameter": None,
           "Bar area": None, "Bars in line": "1"}
BARS = ("bottom", "top", "stirrups")


def entries_of(path):
    """{subsection path: {entry: value}} of a scene, its `include` files read in place."""
    sections = {}
    stack = []

    def read(file):
        with open(file) as f:
            for raw in f:
                line = raw.split("#", 1)[0].strip()
                if not line:
                    continue
                if line.startswith("include "):
                    read(os.path.join(os.path.dirname(file), line[len("include "):].strip()))
                elif line.startswith("subsection "):
                    stack.append(line[len("subsection "):].strip())
                elif line == "end":
                    stack.pop()
                elif line.startswith("set ") and "=" in line:
                    name, value = line[len("set "):].split("=", 1)
                    sections.setdefault(" ".join(stack), {})[name.strip()] = value.strip()

    read(path)
    return sections


def number_or_text(value):
    try:
        return float(value)
    except (TypeError, ValueError):
        return value


def bar_settings(path):
    sections = entries_of(path)
    settings = {}
    for bar in BARS:
        section = sections.get(f"Bar {bar}")
        if section is None:
            sys.exit(f"check_bar_settings.py: {path} has no 'subsection Bar {bar}'")
        settings[bar] = {e: number_or_text(section.get(e, default)) for e, default in ENTRIES.items()}
    return settings


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    root = sys.argv[1]
    failures = []
    for specimen in ("ss2a", "ss3a"):
        impact = os.path.join(root, "parameters", f"{specimen}.prm")
        static = os.path.join(root, "tests", "scenes", "saatci_static", f"{specimen}.prm")
        a, b = bar_settings(impact), bar_settings(static)
        for bar in BARS:
            print(f"{specimen} Bar {bar}: impact {a[bar]}, static {b[bar]}")
            for entry in ENTRIES:
                if a[bar][entry] != b[bar][entry]:
                    failures.append(f"{static}: entry 'Bar {bar}/{entry}' is {b[bar][entry]!r}, "
                                    f"the impact scene {impact} has {a[bar][entry]!r}")
    for f in failures:
        print(f)
    if failures:
        sys.exit(1)
    print("the static and the impact scenes share their bar settings")


if __name__ == "__main__":
    main()

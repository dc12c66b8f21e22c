#!/usr/bin/env python3
"""Edits the entries of a scene (.prm: deal.II ParameterHandler syntax) as text, for the
benchmark scripts (mesh_convergence/study.py, speed/effects_off.py, time_step_limit/scan.py).

A subsection is named by its path: the names of the enclosing `subsection` lines joined by
a space ("Material concrete", "Outer Inner" for `subsection Inner` inside `subsection Outer`),
"" for the top level. Only the text given is read: an `include` line is kept as it is, and
the included file is not followed (edit that file on its own). Comments, blank lines and
the layout of the lines not edited are kept.

A line is a `subsection` line, an `end` line or a `set` line if, stripped of its indentation,
it starts with `subsection `, is `end` or starts with `set ` and holds a `=`; a comment after
`subsection NAME` or `end` on the same line is not recognised (the scenes do not have one).

Standard library only. `python3 scene_edit.py` runs the self-test.
"""


def override(text, changes, add_missing=True, keep_spacing=False):
    """The scene text with `set` entries replaced (or added) in the named subsections
    ("" is the top level).

    changes: {subsection path: {entry: value}}, values as text. An entry found in its
    subsection is replaced where it stands (every time it occurs there; the rest of its line,
    a trailing comment included, goes); the same entry name in another subsection is not
    touched. A value None removes the entry instead.

    add_missing: an entry that its subsection does not have is added before that
    subsection's (first) `end`; a missing top-level entry at the top of the text; a missing
    subsection is appended at the end of the text as one top-level `subsection PATH` (so a
    nested subsection must already be there). add_missing=False: only entries that are there
    are replaced or removed, nothing is added (for an edit of one of several files of a
    scene, e.g. a file and the file it includes).

    keep_spacing: a replaced line keeps everything up to its `=` (indentation, the spaces
    that align the `=` of a block) and gets ' ' + value after it; otherwise it is written
    as indentation + 'set ENTRY = VALUE'. Added lines are always '  set ENTRY = VALUE'."""
    lines = text.splitlines(keepends=True)
    out, stack, done = [], [], set()
    def pending(section):
        return [(k, v) for k, v in changes.get(section, {}).items()
                if (section, k) not in done and v is not None]
    for line in lines:
        s = line.strip()
        section = " ".join(stack)
        if s.startswith("subsection "):
            stack.append(s[len("subsection "):].strip())
        elif s == "end" and stack:
            if add_missing:
                for k, v in pending(section):
                    out.append(f"  set {k} = {v}\n")
                    done.add((section, k))
            stack.pop()
        elif s.startswith("set ") and "=" in s:
            key = s[4:].split("=", 1)[0].strip()
            if key in changes.get(section, {}):
                done.add((section, key))
                value = changes[section][key]
                if value is None:
                    continue
                if keep_spacing:
                    out.append(f"{line[:line.index('=') + 1]} {value}\n")
                else:
                    indent = line[:len(line) - len(line.lstrip())]
                    out.append(f"{indent}set {key} = {value}\n")
                continue
        out.append(line)
    if not add_missing:
        return "".join(out)
    for sec, entries in changes.items():
        missing = [k for k, v in entries.items() if (sec, k) not in done and v is not None]
        if not missing:
            continue
        if sec == "":
            out[0:0] = [f"set {k} = {entries[k]}\n" for k in missing]
        else:
            out.append(f"\nsubsection {sec}\n" + "".join(f"  set {k} = {entries[k]}\n" for k in missing) + "end\n")
    return "".join(out)


def entries(text):
    """The subsections of the text and their `set` entries, as {subsection path: {entry:
    value}} ("" is the top level, always there; a subsection without entries maps to {});
    a value is the text after its `=`, without a trailing comment; of an entry set twice in
    a subsection, the last."""
    found, stack = {"": {}}, []
    for line in text.splitlines():
        s = line.strip()
        if s.startswith("subsection "):
            stack.append(s[len("subsection "):].strip())
            found.setdefault(" ".join(stack), {})
        elif s == "end" and stack:
            stack.pop()
        elif s.startswith("set ") and "=" in s:
            key, value = s[4:].split("=", 1)
            found[" ".join(stack)][key.strip()] = value.split("#", 1)[0].strip()
    return found


def _self_test():
    scene = ("# a scene\n"
             "set Name = test\n"
             "include common.prm\n"
             "\n"
             "subsection Material concrete\n"
             "  set Friction coefficient    = 0.8\n"
             "  # the rate effect\n"
             "  set Strain rate effect      = true  # DIF\n"
             "end\n"
             "\n"
             "subsection Contact\n"
             "  set Friction coefficient = 0.3\n"
             "  subsection Search\n"
             "    set Margin   = 0.01\n"
             "    set Interval = 10\n"
             "  end\n"
             "end\n")
    def check(got, want, what):
        assert got == want, f"{what}:\n--- got\n{got}--- want\n{want}"
    # an entry of a nested subsection; the same name in another subsection is not touched
    check(override(scene, {"Contact Search": {"Margin": "0.02"}}),
          scene.replace("    set Margin   = 0.01\n", "    set Margin = 0.02\n"), "nested")
    check(override(scene, {"Contact": {"Friction coefficient": "0"}}),
          scene.replace("  set Friction coefficient = 0.3\n", "  set Friction coefficient = 0\n"),
          "one subsection's entry")
    # keep_spacing keeps the `=` where it was; the trailing comment goes with the old value
    check(override(scene, {"Material concrete": {"Strain rate effect": "false"}}, keep_spacing=True),
          scene.replace("effect      = true  # DIF\n", "effect      = false\n"), "keep_spacing")
    # a missing entry goes before its subsection's end, a missing top-level one at the top
    check(override(scene, {"Contact": {"Penalty": "1e10"}, "": {"Gravity": "true"}}),
          "set Gravity = true\n" + scene.replace("    set Interval = 10\n  end\nend\n",
                                                 "    set Interval = 10\n  end\n  set Penalty = 1e10\nend\n"),
          "missing entry")
    # a missing subsection is appended
    check(override(scene, {"Time": {"End time": "0.01"}}),
          scene + "\nsubsection Time\n  set End time = 0.01\nend\n", "missing subsection")
    # add_missing=False adds nothing, but still replaces what is there
    check(override(scene, {"Time": {"End time": "0.01"}, "Contact": {"Penalty": "1"}}, add_missing=False),
          scene, "add_missing=False adds nothing")
    check(override(scene, {"Contact": {"Friction coefficient": "0"}}, add_missing=False),
          override(scene, {"Contact": {"Friction coefficient": "0"}}), "add_missing=False replaces")
    # None removes an entry (and does not add it where it is missing)
    check(override(scene, {"Contact Search": {"Interval": None, "Other": None}}),
          scene.replace("    set Interval = 10\n", ""), "None removes")
    # comments, blank lines and the include line are kept
    edited = override(scene, {"Material concrete": {"Friction coefficient": "0.6"}})
    for kept in ("# a scene\n", "include common.prm\n", "  # the rate effect\n", "\n\n"):
        assert kept in edited, f"lost {kept!r}"
    check(override(scene, {}), scene, "no change")
    # entries()
    found = entries(scene)
    assert found[""] == {"Name": "test"}, found[""]
    assert found["Material concrete"]["Strain rate effect"] == "true", found
    assert found["Contact Search"] == {"Margin": "0.01", "Interval": "10"}, found
    assert "Time" not in found and "Search" not in found, found
    print("scene_edit: self-test passed")


if __name__ == "__main__":
    _self_test()

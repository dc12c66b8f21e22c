#!/usr/bin/env python3
"""Rewrites the measured part of a page of doc/: the text between two marker lines, which a
benchmark script owns, while the text around them (the reading written by hand) is kept.
Standard library only. Used by accuracy_cost/accuracy_cost.py and saatci_impact/ensemble.py."""
import os
import sys


def write_between_markers(doc, begin, end, measured, script, new_page=None):
    """Puts `measured` between the lines `begin` and `end` of `doc`. A missing page is
    written from `new_page` (a text holding both markers) if given; a page without the
    markers stops the script (named `script` in the message) and is left as it was."""
    if os.path.exists(doc):
        text = open(doc).read()
    elif new_page is not None:
        text = new_page
    else:
        sys.exit(f"{script}: {doc} does not exist")
    if begin not in text or end not in text:
        sys.exit(f"{script}: {doc} has no marker lines '{begin}' / '{end}'")
    a, b = text.index(begin) + len(begin), text.index(end)
    with open(doc, "w") as f:
        f.write(text[:a] + "\n" + measured + text[b:])

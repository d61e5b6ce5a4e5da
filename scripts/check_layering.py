#!/usr/bin/python3
"""Fails on an include that goes up or across the layering.

  check_layering.py LAYERS_FILE [SOURCE_ROOT]

LAYERS_FILE, written by CMake at configure time (the top-level CMakeLists.txt), has a line per
layer: its folder, a colon, and the folders whose headers it may include (its own and those of
the layers it links, directly or through others). Every .h and .cpp under a layer's folder
belongs to the layer with the longest folder that holds it. Each `#include "a/b/c.h"` of the
project's must name a header of an allowed layer. Prints each offending include as
file:line and exits 1; exits 0 when there is none.
"""

import os
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def read_layers(path):
    layers = {}
    with open(path) as f:
        for line in f:
            if not line.strip():
                continue
            folder, _, allowed = line.partition(":")
            layers[folder.strip()] = set(allowed.split())
    return layers


def layer_of(path, layers):
    """The layer folder holding `path` (relative, with /), the longest that does."""
    holders = [f for f in layers if path == f or path.startswith(f + "/")]
    return max(holders, key=len) if holders else None


def sources(root, folder):
    for directory, _, files in os.walk(os.path.join(root, folder)):
        for name in sorted(files):
            if name.endswith((".h", ".cpp")):
                yield os.path.relpath(os.path.join(directory, name), root).replace(os.sep, "/")


def violations(root, layers):
    found = []
    for folder in sorted(layers):
        for path in sources(root, folder):
            own = layer_of(path, layers)
            if own != folder:
                continue  # a deeper layer's file, checked there
            with open(os.path.join(root, path), errors="replace") as f:
                for number, line in enumerate(f, 1):
                    match = INCLUDE.match(line)
                    if not match:
                        continue
                    target = layer_of(match.group(1), layers)
                    if target is not None and target not in layers[own]:
                        found.append(f"{path}:{number}: includes {match.group(1)} "
                                     f"({target}), which {own} does not link")
    return found


def main(argv):
    if len(argv) not in (2, 3):
        print(__doc__.strip(), file=sys.stderr)
        return 2
    root = argv[2] if len(argv) == 3 else "."
    found = violations(root, read_layers(argv[1]))
    for line in found:
        print(line)
    print(f"{len(found)} include(s) against the layering")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""The core's include graph follows its layers.

check_layers.py --core Filters/Core --layer Common=0 --layer Mesh=1 ... \
                [--above Filters --above IO]

Every #include of a file under --core is resolved by its file name (as the
compiler does with the folders' include paths, whatever relative path is
written) and must name a header of the same folder or of a folder of a lower
layer: never a folder of the same layer (Surface and Improve are siblings),
never a higher one. A core file may not include a header of the VTK layers
above the core (--above: Filters/, IO/) or any VTK header (vtk*.h): the core
never sees a VTK type. Prints every violation with file and line, and the
folder graph it found; exits 1 on any violation.

The libraries (Filters/Core/CMakeLists.txt) make an upward include fail to
compile too (Testing/Layers/CMakeLists.txt checks that); this script also
catches what the include paths cannot: a relative path ("../Volume/x.h"),
and a header that a library reaches through a sibling's PUBLIC link.

--self-test runs the check on small trees written in a temporary folder
(a clean one, an upward, a sibling, a relative-path and a VTK include) and
fails unless it finds exactly the planted violations.
"""
import argparse
import os
import re
import sys
import tempfile

INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^">]+)[">]', re.M)
SOURCE_EXTENSIONS = (".h", ".hxx", ".txx", ".cxx", ".cpp", ".cc")


def headers_of(folder):
    """File names of the headers directly in `folder`."""
    return {f for f in os.listdir(folder) if f.endswith((".h", ".hxx", ".txx"))}


def check(core, layers, above=()):
    """(violations, edges): violations as strings, edges as {(from, to): count}."""
    owner = {}
    for folder in layers:
        path = os.path.join(core, folder)
        if not os.path.isdir(path):
            return ["%s: no such folder (given in --layer)" % path], {}
        for header in headers_of(path):
            if header in owner:
                return ["%s is in both %s and %s: includes by name would be ambiguous"
                        % (header, owner[header], folder)], {}
            owner[header] = folder
    for entry in sorted(os.listdir(core)):
        if os.path.isdir(os.path.join(core, entry)) and entry not in layers:
            return ["%s: a core folder without a layer (add it to the layer table in "
                    "Filters/Core/CMakeLists.txt)" % os.path.join(core, entry)], {}
    vtk_layer = {}
    for folder in above:
        if os.path.isdir(folder):
            for header in headers_of(folder):
                vtk_layer[header] = folder

    violations = []
    edges = {}
    for folder in sorted(layers):
        path = os.path.join(core, folder)
        for name in sorted(os.listdir(path)):
            if not name.endswith(SOURCE_EXTENSIONS):
                continue
            file_path = os.path.join(path, name)
            with open(file_path, encoding="utf-8", errors="replace") as f:
                text = f.read()
            for match in INCLUDE.finditer(text):
                line = text.count("\n", 0, match.start()) + 1
                where = "%s:%d" % (file_path, line)
                included = os.path.basename(match.group(2))
                if included in owner:
                    target = owner[included]
                    if target != folder:
                        edges[(folder, target)] = edges.get((folder, target), 0) + 1
                        if layers[target] >= layers[folder]:
                            kind = "a sibling" if layers[target] == layers[folder] else "a higher"
                            violations.append("%s: %s (%s, layer %d) includes %s from %s layer: %s (%d)"
                                              % (where, folder, name, layers[folder], included, kind,
                                                 target, layers[target]))
                elif included in vtk_layer:
                    violations.append("%s: %s includes %s of the VTK layer (%s/)"
                                      % (where, folder, included, vtk_layer[included]))
                elif re.match(r"vtk[A-Z_]", included):
                    violations.append("%s: %s includes the VTK header %s (the core has no VTK type)"
                                      % (where, folder, included))
                elif match.group(1) == '"':
                    violations.append("%s: %s includes \"%s\", which is no core header"
                                      % (where, folder, match.group(2)))
    return violations, edges


def parse_layers(items):
    layers = {}
    for item in items:
        folder, _, layer = item.partition("=")
        layers[folder] = int(layer)
    return layers


def write(root, path, text):
    full = os.path.join(root, path)
    os.makedirs(os.path.dirname(full), exist_ok=True)
    with open(full, "w") as f:
        f.write(text)


def self_test():
    layers = {"Common": 0, "Mesh": 1, "Surface": 2, "Improve": 2, "Volume": 3}
    failures = 0
    with tempfile.TemporaryDirectory() as tmp:
        core = os.path.join(tmp, "Core")
        above = os.path.join(tmp, "Filters")
        write(tmp, "Core/Common/odtTypes.h", "#include <vector>\n")
        write(tmp, "Core/Mesh/odtQuality.h", '#include "odtTypes.h"\n')
        write(tmp, "Core/Surface/odtRemesher.h", '#include "odtQuality.h"\n#include "odtTypes.h"\n')
        write(tmp, "Core/Improve/odtImprove.h", '#include "odtQuality.h"\n')
        write(tmp, "Core/Volume/odtMesher.h", '#include "odtImprove.h"\n#include "odtRemesher.h"\n')
        write(tmp, "Filters/odtVTKAdaptors.h", '#include "vtkPolyData.h"\n')
        cases = [
            ("clean tree", None, None, 0),
            ("upward include", "Core/Common/odtTypes.cxx", '#include "odtMesher.h"\n', 1),
            ("sibling include", "Core/Surface/odtRemesher.cxx", '#include "odtImprove.h"\n', 1),
            ("relative path upward", "Core/Mesh/odtQuality.cxx", '#include "../Volume/odtMesher.h"\n', 1),
            ("angle brackets upward", "Core/Mesh/odtFaces.cxx", "#include <odtRemesher.h>\n", 1),
            ("VTK layer header", "Core/Volume/odtMesher.cxx", '#include "odtVTKAdaptors.h"\n', 1),
            ("VTK header", "Core/Common/odtGrid.cxx", "#include <vtkPoints.h>\n", 1),
        ]
        for what, path, text, expected in cases:
            if path:
                write(tmp, path, text)
            violations, _ = check(core, layers, [above])
            ok = len(violations) == expected
            failures += not ok
            print("%s: %s: %d violation(s), expected %d%s" % ("ok  " if ok else "FAIL", what, len(violations),
                                                              expected, "".join("\n      " + v for v in violations)))
            if path:
                os.remove(os.path.join(tmp, path))
        # A folder the layer table does not know is an error, not skipped.
        write(tmp, "Core/Parallel/odtPartition.h", '#include "odtMesher.h"\n')
        violations, _ = check(core, layers, [above])
        ok = len(violations) == 1 and "without a layer" in violations[0]
        failures += not ok
        print("%s: a folder without a layer: %s" % ("ok  " if ok else "FAIL", violations))
    return 1 if failures else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--core", help="the core's folder (Filters/Core)")
    parser.add_argument("--layer", action="append", default=[], metavar="FOLDER=N",
                        help="a folder and its layer, 0 at the bottom")
    parser.add_argument("--above", action="append", default=[], metavar="DIR",
                        help="a folder of the VTK layer above the core, whose headers the core may not include")
    parser.add_argument("--self-test", action="store_true")
    args = parser.parse_args()
    if args.self_test:
        return self_test()
    if not args.core or not args.layer:
        parser.error("--core and --layer are required")
    layers = parse_layers(args.layer)
    violations, edges = check(args.core, layers, args.above)
    for (source, target), count in sorted(edges.items(), key=lambda e: (layers[e[0][0]], e[0])):
        print("%-8s -> %-8s %3d include(s)" % (source, target, count))
    for violation in violations:
        print("FAIL: " + violation)
    print("%d violation(s) over the layers %s" % (
        len(violations), ", ".join("%s=%d" % (f, n) for f, n in sorted(layers.items(), key=lambda x: (x[1], x[0])))))
    return 1 if violations else 0


if __name__ == "__main__":
    sys.exit(main())

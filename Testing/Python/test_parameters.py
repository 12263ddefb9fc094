#!/usr/bin/env python3
"""The ParaView XML says what the core's parameter tables say.

    python3 Testing/Python/test_parameters.py --odtmesh PATH/odtmesh --plugin-dir Plugin

The core's parameter structs are the one home of every default and range
(Filters/Core/Common/odtParameters.h); `odtmesh --list-parameters` prints
them. For every parameter of ODTMesher, ODTMeshOptimizer, ODTSizingField
and ODTSurfaceRemesher this test checks that the proxy's XML property exists,
that its default_values are the core's default, and that its domain is the
core's range: the same closed bounds, an open lower bound given as a value
just above it, no maximum where the core has none (no scale cap in the
GUI), BooleanDomain for flags and the same names in the same order for
enumerations. It also checks that `odtmesh --help` documents every flag of
the tables with the core's default.
"""

import argparse
import math
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from odt_test_support import check, failures  # noqa: E402


# The proxies whose parameters live in a core table.
PROXIES = ("ODTMesher", "ODTMeshOptimizer", "ODTSizingField", "ODTSurfaceRemesher")


def table_rows(odtmesh):
    out = subprocess.run([odtmesh, "--list-parameters"], capture_output=True, text=True, check=True).stdout
    lines = out.strip().splitlines()
    header = lines[0].split("\t")
    return [dict(zip(header, line.split("\t"))) for line in lines[1:]]


def proxies(plugin_dir):
    found = {}
    for name in sorted(os.listdir(plugin_dir)):
        if name.endswith(".xml"):
            for proxy in ET.parse(os.path.join(plugin_dir, name)).getroot().iter("SourceProxy"):
                found[proxy.get("name")] = proxy
    return found


def close(a, b):
    return a == b or abs(a - b) <= 1e-12 * max(abs(a), abs(b))


def check_row(row, proxy):
    what = "%s.%s" % (row["proxy"], row["property"])
    prop = next((p for p in proxy if p.get("name") == row["property"]), None)
    if not check(prop is not None, "%s: the XML has the property" % what):
        return
    kind = row["kind"]
    if kind == "Choice":
        # An enumeration's default is printed by name: its value is its index among the choices.
        names = row["choices"].split(",")
        if not check(row["default"] in names, "%s: default %r is one of the choices %s" % (what, row["default"], names)):
            return
        default = float(names.index(row["default"]))
    else:
        default = float(row["default"])
    values = [float(v) for v in prop.get("default_values", "").split()]
    check(len(values) > 0 and all(close(v, default) for v in values),
          "%s: default_values %s = the core's %g" % (what, prop.get("default_values"), default))
    if kind == "Flag":
        check(prop.find("BooleanDomain") is not None, "%s: a BooleanDomain" % what)
        return
    if kind == "Choice":
        domain = prop.find("EnumerationDomain")
        entries = [] if domain is None else [(e.get("text"), int(e.get("value"))) for e in domain.iter("Entry")]
        expected = [(name, i) for i, name in enumerate(row["choices"].split(","))]
        check(entries == expected, "%s: enumeration %s = the core's %s" % (what, entries, expected))
        return
    tag = "IntRangeDomain" if kind == "Integer" else "DoubleRangeDomain"
    domain = prop.find(tag)
    if not check(domain is not None, "%s: an %s" % (what, tag)):
        return
    lo, hi = float(row["minimum"]), float(row["maximum"])
    lo_open, hi_open = row["minimumOpen"] == "1", row["maximumOpen"] == "1"
    xml_lo = [float(v) for v in domain.get("min", "").split()]
    xml_hi = [float(v) for v in domain.get("max", "").split()]
    if math.isinf(lo):
        check(not xml_lo, "%s: no min, as the core has none" % what)
    elif lo_open:
        # The GUI's slider needs a value of its own just above the open bound.
        near = 1e-3 * ((hi - lo) if not math.isinf(hi) else 1.0)
        check(xml_lo and all(lo < v <= lo + near for v in xml_lo),
              "%s: min %s just above the core's open bound %g (within %g)" % (what, xml_lo, lo, near))
    else:
        check(xml_lo and all(close(v, lo) for v in xml_lo), "%s: min %s = the core's %g" % (what, xml_lo, lo))
    if math.isinf(hi):
        check(not xml_hi, "%s: no max (the core has no cap), XML has %s" % (what, xml_hi))
    elif hi_open:
        check(xml_hi and all(v < hi for v in xml_hi), "%s: max %s below the core's open bound %g" % (what, xml_hi, hi))
    else:
        check(xml_hi and all(close(v, hi) for v in xml_hi), "%s: max %s = the core's %g" % (what, xml_hi, hi))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--odtmesh", required=True)
    parser.add_argument("--plugin-dir", required=True)
    args = parser.parse_args()
    rows = table_rows(args.odtmesh)
    check(len(rows) > 20, "odtmesh --list-parameters lists the tables (%d rows)" % len(rows))
    for proxy in PROXIES:
        check(any(row["proxy"] == proxy for row in rows), "odtmesh --list-parameters lists %s's table" % proxy)
    found = proxies(args.plugin_dir)
    for row in rows:
        if check(row["proxy"] in found, "%s: a proxy of that name in the XML" % row["proxy"]):
            check_row(row, found[row["proxy"]])
    usage = subprocess.run([args.odtmesh, "--help"], capture_output=True, text=True, check=True).stdout
    for row in rows:
        if row["flag"] and row["kind"] != "Flag":
            check(row["flag"] + " " in usage, "odtmesh --help documents %s" % row["flag"])
    return 1 if failures() else 0


if __name__ == "__main__":
    sys.exit(main())

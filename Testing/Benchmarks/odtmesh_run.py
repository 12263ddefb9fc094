# SPDX-License-Identifier: BSD-3-Clause
"""One timed odtmesh run for the benchmark scripts of this directory.

timed_odtmesh() runs odtmesh under GNU time (Debian's `time` package) for
the child's peak resident memory; grab() reads one number from its report,
mesh_summary() the output's size and quality.
"""
import re
import subprocess
import time


def timed_odtmesh(odtmesh, args, out, timeout=None):
    """odtmesh ARGS -o OUT --quiet: a dict with status (the exit status, or
    "timeout" past `timeout` seconds), text (its report and messages),
    seconds (wall time) and peak_mb."""
    rss = out + ".rss"
    start = time.monotonic()
    try:
        p = subprocess.run(["/usr/bin/time", "-f", "%M", "-o", rss, odtmesh] + args + ["-o", out, "--quiet"],
                           capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return {"status": "timeout", "text": "", "seconds": time.monotonic() - start, "peak_mb": 0.0}
    seconds = time.monotonic() - start
    with open(rss) as f:
        peak_kb = float(f.read().split()[-1])
    return {"status": p.returncode, "text": p.stdout + p.stderr, "seconds": seconds, "peak_mb": peak_kb / 1024.0}


def grab(text, pattern, cast=float, default=None):
    """The first group of `pattern` in `text`, cast; `default` when absent."""
    m = re.search(pattern, text)
    return cast(m.group(1)) if m else default


def mesh_summary(text):
    """The output's vertex count (0 when absent), mean radius ratio and
    dihedral range (None when absent) from odtmesh's report."""
    return {
        "vertices": grab(text, r"output\s+(\d+) vertices", int, 0),
        "rr": grab(text, r"radius ratio\s+average ([\d.]+)"),
        "min": grab(text, r"dihedral angles\s+minimum ([\d.]+)"),
        "max": grab(text, r"maximum ([\d.]+)°"),
    }

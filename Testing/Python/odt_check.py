# SPDX-License-Identifier: BSD-3-Clause
"""The check helpers of the Python test scripts that run outside pvbatch
(plain /usr/bin/python3): one line per check, a failure list, a summary, and
a logged subprocess run."""
import subprocess
import time

failures = []


def check(ok, what, detail=""):
    """Prints '[PASS] what' or '[FAIL] what (detail)'; records failures."""
    line = "[%s] %s" % ("PASS" if ok else "FAIL", what)
    if detail:
        line += " (%s)" % detail
    print(line, flush=True)
    if not ok:
        failures.append(what)
    return ok


def summary():
    """Prints the failed checks (or that all passed); the exit status."""
    if failures:
        print("%d check(s) FAILED:" % len(failures))
        for f in failures:
            print("  - " + f)
        return 1
    print("all checks passed")
    return 0


def run(cmd, timeout=120, **kwargs):
    """Runs `cmd`, logging it and its exit status and time; text output."""
    print("$ " + " ".join(cmd), flush=True)
    start = time.monotonic()
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=timeout,
                       universal_newlines=True, encoding="utf-8", errors="replace", **kwargs)
    print("  exit %d in %.2f s" % (p.returncode, time.monotonic() - start), flush=True)
    return p

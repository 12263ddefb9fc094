"""What every Python test of this project shares: the PASS/FAIL lines, the
list of failed checks, the closing summary and running a program.

A check prints one line, "[PASS] what" or "[FAIL] what (detail)", so a
failing run says what it got; the test's exit status is summary()'s."""

import subprocess
import time

_failures = []


def check(ok, what, detail=""):
    """Records one check; returns `ok`, so a caller can skip what depends on it."""
    line = "[%s] %s" % ("PASS" if ok else "FAIL", what)
    if detail:
        line += " (%s)" % detail
    print(line, flush=True)
    if not ok:
        _failures.append(what)
    return ok


def failures():
    """The checks that failed so far."""
    return list(_failures)


def summary():
    """Prints the failed checks (or that all passed); the exit status."""
    if _failures:
        print("%d check(s) FAILED:" % len(_failures))
        for f in _failures:
            print("  - " + f)
        return 1
    print("all checks passed")
    return 0


def run(cmd, timeout=120, **kwargs):
    """Runs `cmd` (a list), echoing it, its exit status and its time; its
    output as UTF-8 text whatever the locale (odtmesh prints degree signs);
    `kwargs` (env, cwd, ...) go to subprocess.run."""
    print("$ " + " ".join(cmd), flush=True)
    start = time.monotonic()
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=timeout,
                       universal_newlines=True, encoding="utf-8", errors="replace", **kwargs)
    print("  exit %d in %.2f s" % (p.returncode, time.monotonic() - start), flush=True)
    return p

# SPDX-License-Identifier: BSD-3-Clause
"""Runs a program under a CPU-time limit (plain Python, no VTK).

Shared by the fuzz corpus (Testing/Fuzz/run_corpus.py) and the wild-corpus
benchmark (Testing/Benchmarks/wild_corpus.py). The limit counts CPU
seconds, so that a run on a machine busy with other jobs gets the same work
done as on a quiet one (a wall-clock limit turned slow cases into "hangs"
whenever a second build ran beside the suite); a wall-clock cap catches a
process that waits forever. The process runs in its own session and is
killed with its whole process group.
"""
import os
import signal
import subprocess
import tempfile
import time

CLOCK_TICKS = os.sysconf("SC_CLK_TCK")


def cpu_seconds(pid, children=True):
    """CPU seconds (user + system, all threads) of a running process, from /proc; 0 where /proc is missing.

    With children, also those of the children it has waited for (odtmesh's forked TetGen runs)."""
    try:
        with open("/proc/%d/stat" % pid) as f:
            fields = f.read().rsplit(")", 1)[1].split()
        # proc(5) fields 14-17 (utime, stime, cutime, cstime), counted from 1 before the ")".
        return sum(int(v) for v in fields[11:15 if children else 13]) / CLOCK_TICKS
    except (OSError, IndexError, ValueError):
        return 0.0


def peak_rss_mib(pid):
    """Peak resident memory (VmHWM) of a running process, MiB; None where /proc is missing or it has exited."""
    try:
        with open("/proc/%d/status" % pid) as f:
            for line in f:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) / 1024.0
    except (OSError, IndexError, ValueError):
        pass
    return None


class BoundedRun:
    """The outcome of run_bounded."""

    def __init__(self, returncode, stdout, stderr, timed_out, seconds, cpu_seconds, peak_mib):
        self.returncode = returncode  # the exit status (negative: a signal); None when timed out
        self.stdout = stdout
        self.stderr = stderr  # "" with merge_output (everything is in stdout)
        self.timed_out = timed_out  # "" or why it was killed
        self.seconds = seconds  # wall clock
        self.cpu_seconds = cpu_seconds  # wait4's user + system time of the process and its waited children
        self.peak_mib = peak_mib  # see run_bounded


def run_bounded(cmd, cpu_limit, wall_limit, cwd=None, env=None, merge_output=False, children=True, poll=0.05):
    """Runs cmd, killing it (with its process group) past cpu_limit CPU seconds or wall_limit seconds.

    children: whether the CPU limit counts the children the process has waited for (cpu_seconds).
    The peak memory is the largest VmHWM read from /proc while the process runs (every poll), not wait4's
    ru_maxrss: Linux carries the high-water mark of the exec'ing process's old memory over execve, and
    subprocess forks (or vforks) this Python, so ru_maxrss would report the caller's own peak (it grew with
    every model of the benchmark: 205 MiB for a 66-triangle run). A peak reached in the last poll interval
    before exit is missed; a run that ends before the first poll gets None."""
    start = time.perf_counter()
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        proc = subprocess.Popen(cmd, cwd=cwd, env=env, stdout=out, stderr=subprocess.STDOUT if merge_output else err,
                                start_new_session=True)
        status, timed_out, peak, polls = None, "", None, 0
        while True:
            # Popen has returned, so the child has exec'd: this is the program's memory. Not read before the
            # first sleep: a run that ends within it would get the few kB of a program that has just started.
            hwm = peak_rss_mib(proc.pid) if polls else None
            polls += 1
            if hwm is not None:  # None once it has exited (a zombie has no memory left)
                peak = hwm if peak is None else max(peak, hwm)
            pid, st, usage = os.wait4(proc.pid, os.WNOHANG)
            if pid:
                status = os.waitstatus_to_exitcode(st)
                break
            used = cpu_seconds(proc.pid, children)
            if used > cpu_limit:
                timed_out = "no exit within %g CPU s" % cpu_limit
            elif time.perf_counter() - start > wall_limit:
                timed_out = "no exit within %g s (%.0f CPU s)" % (wall_limit, used)
            if timed_out:
                try:
                    os.killpg(proc.pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
                _, st, usage = os.wait4(proc.pid, 0)
                break
            time.sleep(poll)
        # Reaped by wait4 above: tell Popen, so that it does not wait again.
        proc.returncode = status if status is not None else -signal.SIGKILL
        seconds = time.perf_counter() - start
        out.seek(0)
        err.seek(0)
        return BoundedRun(status, out.read().decode("utf-8", "replace"), err.read().decode("utf-8", "replace"),
                          timed_out, seconds, usage.ru_utime + usage.ru_stime, peak)

#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Runs one GUI test: an XML event playback in the real ParaView GUI, under Xvfb.

    /usr/bin/python3 Testing/GUI/gui_test.py --xml Testing/GUI/mesher.xml
        --plugin-dir BUILD/lib/paraview-plugins/ODTMesh --plugin-xml Plugin --data Data
        [--baseline Testing/Data/Baseline/gui_mesher.png] [--threshold 10]
        [--tetgen tetgen] [--tmp DIR] [--timeout 150] [--docs-images docs/images]

1. Prepares the inputs the XML opens besides Data/: an open cube (the
   "broken surface", cube_coarse without two triangles) and, with --tetgen,
   TetGen's -pq1.414 mesh of Data/cube_coarse.vtp as a .vtu.
2. Writes the XML with @DATA@, @TMP@ and @DOCS@ replaced by absolute paths.
3. Runs `xvfb-run -a paraview --dr --test-script=X.xml [--test-baseline=B.png
   --test-threshold=T] --test-directory=TMP --data-directory=DATA --exit` with
   PV_PLUGIN_PATH set to the plugin's folder (ParaView loads the plugin
   from there at start-up), PYTHONPATH holding this folder (gui_checks.py,
   called from the XML through the Python shell) and a timeout (the whole
   process group is killed when it expires: the test fails, never hangs).
4. Passes when ParaView exits with 0 (every event played, every <pqcheck>
   matched, the view matched the baseline within the threshold), printed no
   "ERROR:" line outside the --expect-error patterns, and the GUI checks'
   report (gui_checks.py) has no failed check and reaches done().
Re-recording a baseline: see docs/testing.md ("GUI tests").
"""
import argparse
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "Python"))
from odt_test_support import check, summary  # noqa: E402


def write_open_cube(data, path):
    """cube_coarse.vtp without two adjacent triangles: an open surface (inline binary: the Debian expat trap)."""
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    r = vtkXMLPolyDataReader()
    r.SetFileName(os.path.join(data, "cube_coarse.vtp"))
    r.Update()
    src = r.GetOutput()
    polys = vtkCellArray()
    for i in range(2, src.GetNumberOfCells()):
        polys.InsertNextCell(src.GetCell(i).GetPointIds())
    out = vtkPolyData()
    out.SetPoints(src.GetPoints())
    out.SetPolys(polys)
    w = vtkXMLPolyDataWriter()
    w.SetFileName(path)
    w.SetInputData(out)
    w.SetDataModeToBinary()
    w.Write()


def write_tetgen_mesh(tetgen, data, tmp, path, inverted_path):
    """TetGen's own program meshes cube_coarse (-pq1.414, as cli.optimize); the
    tets as a .vtu, and a copy with its first tet inverted (two vertices swapped)."""
    sys.path.insert(0, os.path.join(here, "..", "Python"))
    import test_optimize as t
    off = os.path.join(tmp, "cube_tetgen.off")
    t.write_off(os.path.join(data, "cube_coarse.vtp"), off)
    p = subprocess.run([tetgen, "-pq1.414a0.01gQ", off], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True, timeout=120)
    medit = os.path.join(tmp, "cube_tetgen.1.mesh")
    if p.returncode != 0 or not os.path.exists(medit):
        raise RuntimeError("tetgen failed: " + p.stdout)
    points, tets = t.read_medit(medit)
    t.write_vtu(path, points, tets, [1] * len(tets))
    bad = tets.copy()
    bad[0, [0, 1]] = bad[0, [1, 0]]
    t.write_vtu(inverted_path, points, bad, [1] * len(bad))


def run_gui(cmd, env, timeout):
    """Runs the GUI in its own session; kills the whole group on timeout."""
    print("$ " + " ".join(cmd), flush=True)
    start = time.monotonic()
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True,
                            errors="replace", env=env, start_new_session=True)
    timed_out = False
    try:
        output, _ = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        timed_out = True
        output = ""
        for sig in (signal.SIGTERM, signal.SIGKILL):
            try:
                os.killpg(proc.pid, sig)
            except ProcessLookupError:
                break
            try:
                output, _ = proc.communicate(timeout=10)
                break
            except subprocess.TimeoutExpired:
                pass
    return proc.returncode, output or "", timed_out, time.monotonic() - start


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--xml", required=True, help="the XML playback (with @DATA@, @TMP@, @DOCS@)")
    parser.add_argument("--plugin-dir", required=True, help="the folder of ODTMesh.so (PV_PLUGIN_PATH)")
    parser.add_argument("--plugin-xml", required=True, help="the plugin's XML folder (Plugin/), for the panel checks")
    parser.add_argument("--data", required=True)
    parser.add_argument("--baseline", help="PNG the active view is compared with at the end")
    parser.add_argument("--threshold", type=int, default=10, help="ParaView's image comparison threshold")
    parser.add_argument("--tetgen", help="the tetgen program: makes @TMP@/cube_tetgen.vtu and @TMP@/inverted_tet.vtu")
    parser.add_argument("--paraview", default=shutil.which("paraview") or "paraview")
    parser.add_argument("--xvfb-run", dest="xvfb_run", default=shutil.which("xvfb-run") or "xvfb-run")
    parser.add_argument("--tmp", required=True)
    parser.add_argument("--timeout", type=float, default=150.0)
    parser.add_argument("--expect-error", action="append", default=[],
                        help="regular expression of an ERROR line this test expects (repeatable)")
    parser.add_argument("--docs-images", default="", help="folder where the XML saves the README's pictures")
    args = parser.parse_args()

    tmp = os.path.abspath(args.tmp)
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(tmp)
    data = os.path.abspath(args.data)
    write_open_cube(data, os.path.join(tmp, "open_cube.vtp"))
    if args.tetgen:
        write_tetgen_mesh(args.tetgen, data, tmp, os.path.join(tmp, "cube_tetgen.vtu"),
                          os.path.join(tmp, "inverted_tet.vtu"))

    with open(args.xml) as f:
        xml = f.read()
    docs = os.path.abspath(args.docs_images) if args.docs_images else ""
    xml = xml.replace("@DATA@", data).replace("@TMP@", tmp).replace("@DOCS@", docs)
    script = os.path.join(tmp, os.path.basename(args.xml))
    with open(script, "w") as f:
        f.write(xml)
    report = os.path.join(tmp, "gui_report.json")

    env = dict(os.environ)
    env["PV_PLUGIN_PATH"] = os.path.abspath(args.plugin_dir)
    env["PYTHONPATH"] = here + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
    env["ODT_GUI_REPORT"] = report
    env["ODT_GUI_PLUGIN_XML"] = os.path.abspath(args.plugin_xml)
    xdg = os.path.join(tmp, "xdg-runtime")
    os.makedirs(xdg, mode=0o700)
    env["XDG_RUNTIME_DIR"] = xdg
    # One thread: the 2 shared cores, and the same mesh as the baselines'.
    env.setdefault("OMP_NUM_THREADS", "1")

    cmd = [args.xvfb_run, "-a", "-s", "-screen 0 1280x1024x24", args.paraview, "--dr",
           "--data-directory=" + data, "--test-directory=" + tmp, "--test-script=" + script]
    if args.baseline:
        cmd += ["--test-baseline=" + os.path.abspath(args.baseline), "--test-threshold=%d" % args.threshold]
    cmd += ["--exit"]
    code, output, timed_out, elapsed = run_gui(cmd, env, args.timeout)
    print("  exit %s after %.1f s" % (code, elapsed))
    lines = output.splitlines()
    with open(os.path.join(tmp, "paraview.log"), "w") as f:
        f.write(output)
    print("  paraview output (all of it in %s):" % os.path.join(tmp, "paraview.log"))
    for line in lines[-60:]:
        print("    " + line)

    checks = []
    if os.path.isfile(report):
        with open(report) as f:
            checks = json.load(f)
    if timed_out:
        check(False, "the GUI played the test and exited within %g s" % args.timeout,
              "killed after %.1f s; last GUI check: %r" % (elapsed, checks[-1]["what"] if checks else None))
    else:
        check(code == 0, "ParaView exits with 0 (events played, <pqcheck>s matched%s)"
              % (", image within threshold %d of %s" % (args.threshold, os.path.basename(args.baseline))
                 if args.baseline else ""), "status %s" % code)
    expected = [re.compile(e) for e in args.expect_error]
    errors = [l for l in lines if "ERROR" in l and not any(e.search(l) for e in expected)]
    check(not errors, "no unexpected ERROR line in ParaView's output", "; ".join(errors[:5]))
    for e, pattern in zip(expected, args.expect_error):
        check(any(e.search(l) for l in lines), "the expected error %r was printed" % pattern)
    for c in checks:
        check(c["ok"], "GUI: " + c["what"], c["detail"] if not c["ok"] or len(c["detail"]) < 120 else "")
    check(any(c["what"] == "done" for c in checks), "the GUI checks ran to the end (done())",
          "%d checks reported" % len(checks))
    if args.baseline and code != 0:
        made = os.path.join(tmp, os.path.basename(args.baseline))
        if os.path.isfile(made):
            print("  the test image is %s (copy it over the baseline to re-record)" % made)
    return summary()


if __name__ == "__main__":
    sys.exit(main())

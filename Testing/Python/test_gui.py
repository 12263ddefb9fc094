#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""The ODTMesh plugin in the real ParaView GUI, under Xvfb.

    /usr/bin/python3 Testing/Python/test_gui.py --plugin PATH/ODTMesh.so --data DATA_DIR
        [--paraview paraview] [--xvfb-run xvfb-run] [--tmp DIR] [--timeout 60]

Writes a ParaView script that loads the plugin, meshes Data/cube_coarse.vtp
with 200 interior points, computes an ODT Sizing Field (24^3) of it and
remeshes it with the ODT Surface Remesher (400 vertices), shows
the mesh coloured by RadiusRatio, renders and saves
a screenshot; runs `xvfb-run -a paraview --dr --script=... --exit` with a
timeout (the whole process group is killed when it expires, so the test fails
instead of hanging); then checks the script's report and that the PNG exists
and is not blank. Use Debian's /usr/bin/python3 (vtkmodules, numpy).
"""
import argparse
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from odt_test_support import check, failures, summary  # noqa: E402


GUI_SCRIPT = r'''
import json, traceback
report = {"stage": "started"}
def save():
    with open(%(report)r, "w") as f:
        json.dump(report, f)
save()
try:
    from paraview.simple import *
    LoadPlugin(%(plugin)r, remote=False, ns=globals())
    report["stage"] = "plugin loaded"; save()
    reader = XMLPolyDataReader(FileName=[%(surface)r])
    mesher = ODTMesher(Input=reader)
    mesher.NumberOfInteriorPoints = 200
    mesher.RandomSeed = 1
    mesher.UpdatePipeline()
    info = mesher.GetDataInformation()
    report["cells"] = info.GetNumberOfCells()
    report["points"] = info.GetNumberOfPoints()
    report["label"] = mesher.SMProxy.GetXMLLabel()
    rr = info.GetCellDataInformation().GetArrayInformation("RadiusRatio")
    report["radius_ratio_range"] = list(rr.GetComponentRange(0)) if rr is not None else None
    report["stage"] = "meshed"; save()
    sizing = ODTSizingField(Input=reader)
    sizing.Dimensions = [24, 24, 24]
    sizing.UpdatePipeline()
    sinfo = sizing.GetDataInformation()
    report["sizing_points"] = sinfo.GetNumberOfPoints()
    report["sizing_label"] = sizing.SMProxy.GetXMLLabel()
    report["sizing_arrays"] = [sinfo.GetPointDataInformation().GetArrayInformation(i).GetName()
                               for i in range(sinfo.GetPointDataInformation().GetNumberOfArrays())]
    report["stage"] = "sizing field"; save()
    remesher = ODTSurfaceRemesher(Input=reader)
    remesher.NumberOfSurfacePoints = 400
    remesher.UpdatePipeline()
    rinfo = remesher.GetDataInformation()
    report["remesh_points"] = rinfo.GetNumberOfPoints()
    report["remesh_label"] = remesher.SMProxy.GetXMLLabel()
    report["stage"] = "surface remesher"; save()
    view = GetActiveViewOrCreate("RenderView")
    display = Show(mesher, view)
    display.SetRepresentationType("Surface With Edges")
    ColorBy(display, ("CELLS", "RadiusRatio"))
    display.RescaleTransferFunctionToDataRange(True, False)
    view.CameraPosition = [4.0, 3.0, 5.0]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.ResetCamera()
    Render(view)
    SaveScreenshot(%(png)r, view, ImageResolution=[640, 480])
    report["stage"] = "done"; save()
except Exception:
    report["error"] = traceback.format_exc()
    save()
'''


def read_png(path):
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    image = r.GetOutput()
    dims = image.GetDimensions()
    scalars = image.GetPointData().GetScalars()
    if scalars is None:
        return None
    pixels = vtk_to_numpy(scalars).reshape(dims[1], dims[0], -1)
    return pixels[:, :, :3].astype(np.int32)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--data", required=True)
    parser.add_argument("--paraview", default=shutil.which("paraview") or "paraview")
    parser.add_argument("--xvfb-run", dest="xvfb_run", default=shutil.which("xvfb-run") or "xvfb-run")
    parser.add_argument("--tmp")
    parser.add_argument("--timeout", type=float, default=60.0,
                        help="seconds the GUI gets to start, run the script and exit")
    args = parser.parse_args()
    if args.tmp:
        shutil.rmtree(args.tmp, ignore_errors=True)
        os.makedirs(args.tmp)
        tmp = os.path.abspath(args.tmp)
    else:
        tmp = tempfile.mkdtemp(prefix="odtmesh-gui-")
    png = os.path.join(tmp, "cube_coarse_radius_ratio.png")
    report_path = os.path.join(tmp, "report.json")
    script = os.path.join(tmp, "gui_script.py")
    with open(script, "w") as f:
        f.write(GUI_SCRIPT % {"report": report_path, "plugin": os.path.abspath(args.plugin),
                              "surface": os.path.join(os.path.abspath(args.data), "cube_coarse.vtp"), "png": png})

    cmd = [args.xvfb_run, "-a", "-s", "-screen 0 1280x1024x24", args.paraview, "--dr",
           "--script=" + script, "--exit"]
    print("$ " + " ".join(cmd), flush=True)
    start = time.monotonic()
    # Own session: on timeout the whole group (xvfb-run, Xvfb, paraview) is killed.
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True,
                            start_new_session=True)
    try:
        output, _ = proc.communicate(timeout=args.timeout)
        timed_out = False
    except subprocess.TimeoutExpired:
        timed_out = True
        for sig in (signal.SIGTERM, signal.SIGKILL):
            try:
                os.killpg(proc.pid, sig)
            except ProcessLookupError:
                break
            try:
                output, _ = proc.communicate(timeout=10)
                break
            except subprocess.TimeoutExpired:
                output = ""
    elapsed = time.monotonic() - start
    print("  exit %s after %.1f s" % (proc.returncode, elapsed))
    if output and output.strip():
        print("  paraview output (last lines):")
        for line in output.strip().splitlines()[-15:]:
            print("    " + line)

    report = {}
    if os.path.isfile(report_path):
        with open(report_path) as f:
            report = json.load(f)
    if timed_out:
        check(False, "the ParaView GUI ran the script and exited within %g s" % args.timeout,
              "killed after %.1f s; the script reached stage %r" % (elapsed, report.get("stage", "not started")))
    else:
        check(proc.returncode == 0, "the ParaView GUI exits with status 0", "status %d, %.1f s" %
              (proc.returncode, elapsed))
    check(report.get("stage") == "done", "the GUI script ran to the end",
          "stage %r%s" % (report.get("stage"), (", error: " + report["error"].strip().splitlines()[-1])
                          if report.get("error") else ""))
    if report.get("error"):
        print(report["error"])
    if "cells" in report:
        check(report["cells"] > 0, "the mesh has cells in the GUI session",
              "%d cells, %d points" % (report["cells"], report["points"]))
        check(report["points"] >= 218 + 200, "the mesh has at least 218 + 200 points", "%d" % report["points"])
        check(report.get("label") == "ODT Mesher", "the filter's label is 'ODT Mesher'", repr(report.get("label")))
    if "sizing_points" in report:
        check(report["sizing_points"] == 24 ** 3, "ODT Sizing Field gives a 24^3 grid in the GUI session",
              "%d points" % report["sizing_points"])
        check(report.get("sizing_label") == "ODT Sizing Field", "the sizing filter's label is 'ODT Sizing Field'",
              repr(report.get("sizing_label")))
        check(set(report.get("sizing_arrays", [])) >= {"Sizing", "Density", "SurfaceDensity", "LocalFeatureSize"},
              "the sizing field has Sizing, Density, SurfaceDensity, LocalFeatureSize", repr(report.get("sizing_arrays")))
        check(report.get("remesh_label") == "ODT Surface Remesher" and
              abs(report.get("remesh_points", 0) - 400) <= 40,
              "ODT Surface Remesher gives about 400 vertices in the GUI session",
              "%r, %r points" % (report.get("remesh_label"), report.get("remesh_points")))
        rr = report.get("radius_ratio_range")
        check(rr is not None and 0 < rr[0] <= rr[1] <= 1.0 + 1e-12, "RadiusRatio is there, within (0, 1]",
              "range %r" % (rr,))

    if check(os.path.isfile(png) and os.path.getsize(png) > 0, "the screenshot PNG exists", png):
        pixels = read_png(png)
        if check(pixels is not None and pixels.size > 0, "the PNG can be read"):
            h, w, _ = pixels.shape
            background = np.median(np.concatenate([pixels[0, :], pixels[-1, :], pixels[:, 0], pixels[:, -1]]),
                                   axis=0)
            differs = np.abs(pixels - background).sum(axis=2) > 30
            fraction = float(differs.mean())
            colours = len(np.unique(pixels.reshape(-1, 3), axis=0))
            check((w, h) == (640, 480), "the PNG is 640 x 480", "%d x %d" % (w, h))
            check(fraction > 0.05, "the PNG is not blank: > 5% of the pixels differ from the background",
                  "%.1f%% differ" % (100 * fraction))
            check(colours > 50, "the PNG shows a colour map (> 50 distinct colours)", "%d colours" % colours)

    return summary()


if __name__ == "__main__":
    sys.exit(main())

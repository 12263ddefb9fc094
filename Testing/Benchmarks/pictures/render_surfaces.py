"""Render a surface before and after remeshing side by side, headless.

    pvbatch render_surfaces.py BEFORE.vtp AFTER.vtp OUT.png [--title TEXT] [--view X Y Z]

Both surfaces are drawn as Surface With Edges, coloured by the smallest angle
of each triangle (Verdict's triangle MinAngle, degrees) on the fixed range
[0, 60] (60 = equilateral), from the same camera, with the vertex count, the
minimum and the mean smallest angle under each. An Xvfb is started when
there is no DISPLAY (render_mesh.py's helper).
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import render_mesh  # noqa: E402  (the Xvfb helper and PNG quantiser)

if __name__ == "__main__":
    render_mesh._start_xvfb()

from paraview.simple import (ColorBy, CreateView, GetColorTransferFunction, GetScalarBar,  # noqa: E402
                             MeshQuality, Render, SaveScreenshot, Show, Text, XMLPolyDataReader,
                             servermanager)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("before")
    ap.add_argument("after")
    ap.add_argument("out")
    ap.add_argument("--title", default="")
    ap.add_argument("--view", type=float, nargs=3, default=(1.0, -1.6, 1.3))
    ap.add_argument("--size", type=int, nargs=2, default=(1600, 800))
    args = ap.parse_args(argv)
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy

    parts = []
    for k, (path, label) in enumerate(((args.before, "input"), (args.after, "remeshed"))):
        reader = XMLPolyDataReader(FileName=[path])
        quality = MeshQuality(Input=reader)
        quality.TriangleQualityMeasure = "Minimum Angle"
        data = servermanager.Fetch(quality)
        angles = vtk_to_numpy(data.GetCellData().GetArray("Quality"))
        view = CreateView("RenderView")
        view.ViewSize = [args.size[0] // 2, args.size[1]]
        view.Background = [1, 1, 1]
        view.OrientationAxesVisibility = 0
        try:
            view.UseColorPaletteForBackground = 0
        except AttributeError:
            pass
        display = Show(quality, view)
        display.SetRepresentationType("Surface With Edges")
        display.EdgeColor = [0.15, 0.15, 0.15]
        ColorBy(display, ("CELLS", "Quality"))
        lut = GetColorTransferFunction("Quality")
        lut.ApplyPreset("Turbo", True)
        lut.RescaleTransferFunction(0.0, 60.0)
        lut.AutomaticRescaleRangeMode = "Never"
        bar = GetScalarBar(lut, view)
        bar.Title = "smallest angle (deg)"
        bar.ComponentTitle = ""
        bar.TitleColor = bar.LabelColor = [0, 0, 0]
        display.SetScalarBarVisibility(view, k == 1)
        text = Text(Text="%s%s: %d vertices, %d triangles\nmin angle %.1f, mean smallest angle %.1f, %.1f%% below 30"
                    % (args.title + " " if args.title and k == 0 else "", label, data.GetNumberOfPoints(),
                       data.GetNumberOfCells(), float(angles.min()), float(angles.mean()),
                       100.0 * float((angles < 30).mean())))
        td = Show(text, view)
        td.Color = [0, 0, 0]
        td.FontSize = 13
        td.WindowLocation = "Lower Left Corner"
        Render(view)  # the first render resets the camera: set ours after it
        b = data.GetBounds()
        centre = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
        radius = 0.5 * float(np.linalg.norm([b[1] - b[0], b[3] - b[2], b[5] - b[4]]))
        d = np.array(args.view) / np.linalg.norm(args.view)
        view.CameraFocalPoint = centre
        view.CameraPosition = list(np.array(centre) + 4.6 * radius * d)
        view.CameraViewUp = [0, 0, 1]
        view.CameraParallelProjection = 0
        Render(view)
        part = "%s.part%d.png" % (args.out, k)
        SaveScreenshot(part, view, ImageResolution=[args.size[0] // 2, args.size[1]])
        parts.append(part)
    from PIL import Image
    images = [Image.open(p).convert("RGB") for p in parts]
    joined = Image.new("RGB", (sum(i.width for i in images), max(i.height for i in images)), (255, 255, 255))
    x = 0
    for i in images:
        joined.paste(i, (x, 0))
        x += i.width
    joined.save(args.out)
    for p in parts:
        os.remove(p)
    render_mesh.quantise(args.out, 256)
    print("wrote", args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

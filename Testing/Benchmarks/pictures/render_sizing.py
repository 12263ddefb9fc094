"""Pictures of the automatic sizing field and of the graded mesh it gives.

    pvbatch render_sizing.py --plugin ODTMesh.so SURFACE.vtp OUT_PREFIX [options]

Writes OUT_PREFIX_sizing.png (the slice z = 0 of the ODT Sizing Field's
`Sizing` array through the shape, log colour scale, with the surface's
feature edges) and OUT_PREFIX_mesh.png (ODTSizingField -> ODTMesher, the
mesh cut by the plane z = 0 with whole tets (crinkle clip), coloured by the
size of each tet (the edge of the regular tet of its volume), same colour scale as the sizing). Prints the
mesh size and the mean tet edge length in the fin (x > 1.1) and in the
block's core (|x|, |y|, |z| < 0.7) of Data/thin_thick.vtp.

Without a DISPLAY an Xvfb is started for the run (render_mesh.py's helper).
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from render_mesh import _start_xvfb, quantise  # noqa: E402

if __name__ == "__main__":
    _start_xvfb()

from paraview.simple import *  # noqa: F401,F403  (LoadPlugin puts the proxies here)
from paraview.simple import (Calculator, Clip, CreateView, ExtractSurface, FeatureEdges,  # noqa: E402
                             GetColorTransferFunction, GetScalarBar, LoadPlugin, Render, SaveScreenshot,
                             Show, Slice, Text, XMLPolyDataReader, servermanager)
import paraview.simple as simple  # noqa: E402


def parse(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--plugin", required=True, help="path of ODTMesh.so")
    ap.add_argument("surface")
    ap.add_argument("out_prefix")
    ap.add_argument("--dimensions", type=int, nargs=3, default=(96, 56, 56))
    ap.add_argument("--points", type=int, default=4000)
    ap.add_argument("--iterations", type=int, default=100)
    ap.add_argument("--size", type=int, nargs=2, default=(1200, 800))
    return ap.parse_args(argv)


def view_of(size):
    view = CreateView("RenderView")
    view.ViewSize = list(size)
    view.OrientationAxesVisibility = 0
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.Background = [1.0, 1.0, 1.0]
    if hasattr(view, "BackgroundColorMode"):
        view.BackgroundColorMode = "Single Color"
    return view


def camera(view, centre, diag):
    view.CameraFocalPoint = centre
    view.CameraPosition = [centre[0] + 0.35 * diag, centre[1] - 1.2 * diag, centre[2] + 1.1 * diag]
    view.CameraViewUp = [0, 0, 1]
    view.CameraParallelProjection = 0
    view.CameraViewAngle = 24


def colour(rep, array, association, lo, hi, title, view):
    simple.ColorBy(rep, (association, array))
    lut = GetColorTransferFunction(array)
    lut.AutomaticRescaleRangeMode = "Never"
    lut.ApplyPreset("Viridis (matplotlib)", True)
    lut.RescaleTransferFunction(lo, hi)
    lut.MapControlPointsToLogSpace()
    lut.UseLogScale = 1
    rep.LookupTable = lut
    bar = GetScalarBar(lut, view)
    bar.Title = title
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0.1, 0.1, 0.1]
    bar.Visibility = 1
    rep.SetScalarBarVisibility(view, True)


def title(view, text):
    t = Text(Text=text)
    r = Show(t, view)
    r.Color = [0.1, 0.1, 0.1]
    r.FontSize = 13
    r.WindowLocation = "Upper Left Corner"


def main(argv):
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    args = parse(argv)
    LoadPlugin(args.plugin, remote=False, ns=globals())
    surface = XMLPolyDataReader(FileName=[os.path.abspath(args.surface)])
    sizing = ODTSizingField(Input=surface)
    sizing.Dimensions = list(args.dimensions)
    sizing.UpdatePipeline()
    image = servermanager.Fetch(sizing)
    mu = vtk_to_numpy(image.GetPointData().GetArray("Sizing"))
    lo, hi = float(mu.min()), float(mu.max())
    print("render_sizing: sizing %.4g .. %.4g on %s" % (lo, hi, list(image.GetDimensions())))
    b = surface.GetDataInformation().GetBounds()
    centre = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
    diag = float(np.sqrt((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2))

    edges = FeatureEdges(Input=ExtractSurface(Input=surface))
    edges.BoundaryEdges = 0
    edges.ManifoldEdges = 0
    edges.NonManifoldEdges = 0
    edges.FeatureEdges = 1
    edges.FeatureAngle = 30.0

    # --- the sizing field: slice z = 0
    view = view_of(args.size)
    cut = Slice(Input=sizing)
    cut.SliceType = "Plane"
    cut.SliceType.Origin = [centre[0], centre[1], 0.0]
    cut.SliceType.Normal = [0, 0, 1]
    rep = Show(cut, view)
    colour(rep, "Sizing", "POINTS", lo, hi, "Sizing", view)
    ctx = Show(surface, view)
    ctx.ColorArrayName = ["POINTS", ""]
    ctx.DiffuseColor = [0.62, 0.66, 0.72]
    ctx.Opacity = 0.18
    er = Show(edges, view)
    er.ColorArrayName = ["POINTS", ""]
    er.AmbientColor = er.DiffuseColor = [0.15, 0.15, 0.15]
    er.LineWidth = 1.5
    title(view, "ODT Sizing Field on %s: slice z = 0 of Sizing (FeatureScale 1, Gradation 0.4, %s grid)"
          % (os.path.basename(args.surface), "x".join(str(d) for d in args.dimensions)))
    camera(view, centre, diag)
    Render(view)
    out = args.out_prefix + "_sizing.png"
    SaveScreenshot(out, view, ImageResolution=list(args.size))
    quantise(out, 256)
    print("render_sizing: wrote %s" % out)

    # --- the graded mesh
    mesher = ODTMesher(Input=surface, Density=sizing)
    mesher.DensityArray = ["POINTS", "Density"]
    mesher.RemeshBoundary = 0  # the README's picture: the sizing field alone grades the mesh
    mesher.NumberOfInteriorPoints = args.points
    mesher.Optimizer = "LBFGS"
    mesher.MaxIterations = args.iterations
    mesher.RandomSeed = 1
    mesher.UpdatePipeline()
    mesh = servermanager.Fetch(mesher)
    P = vtk_to_numpy(mesh.GetPoints().GetData()).astype(np.float64)
    conn = vtk_to_numpy(mesh.GetCells().GetConnectivityArray()).astype(np.int64).reshape(-1, 4)
    X = P[conn]
    length = np.mean([np.linalg.norm(X[:, i] - X[:, j], axis=1) for i in range(4) for j in range(i + 1, 4)], axis=0)
    c = X.mean(axis=1)
    fin = c[:, 0] > 1.1
    core = np.all(np.abs(c) < 0.7, axis=1)
    print("render_sizing: mesh %d points, %d tets; mean tet edge: fin %.4f (%d tets), block core %.4f (%d tets), "
          "ratio %.2f" % (mesh.GetNumberOfPoints(), len(conn), length[fin].mean(), fin.sum(), length[core].mean(),
                          core.sum(), length[core].mean() / length[fin].mean()))

    view2 = view_of(args.size)
    clip = Clip(Input=mesher)
    clip.ClipType = "Plane"
    clip.ClipType.Origin = [centre[0], centre[1], 0.0]
    clip.ClipType.Normal = [0, 0, 1]
    clip.Crinkleclip = 1
    clip.Invert = 1
    # tet size for the colour: the edge of the regular tet of the same volume
    calc = simple.PythonCalculator(Input=clip)
    calc.ArrayAssociation = "Cell Data"
    calc.ArrayName = "TetSize"
    calc.Expression = "(8.48528137423857 * abs(Volume)) ** (1.0 / 3.0)"
    rep2 = Show(calc, view2)
    rep2.Representation = "Surface With Edges"
    rep2.EdgeColor = [0.2, 0.2, 0.2]
    colour(rep2, "TetSize", "CELLS", lo, hi, "Tet size\n(regular-tet edge\nof the same volume)", view2)
    ctx2 = Show(surface, view2)
    ctx2.ColorArrayName = ["POINTS", ""]
    ctx2.DiffuseColor = [0.62, 0.66, 0.72]
    ctx2.Opacity = 0.15
    er2 = Show(edges, view2)
    er2.ColorArrayName = ["POINTS", ""]
    er2.AmbientColor = er2.DiffuseColor = [0.15, 0.15, 0.15]
    title(view2, "ODTSizingField -> ODTMesher (%d interior points, L-BFGS): tets below z = 0; fin/core mean edge "
          "%.3f / %.3f" % (args.points, length[fin].mean(), length[core].mean()))
    camera(view2, centre, diag)
    Render(view2)
    out = args.out_prefix + "_mesh.png"
    SaveScreenshot(out, view2, ImageResolution=list(args.size))
    quantise(out, 256)
    print("render_sizing: wrote %s" % out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

"""Render a tetrahedral mesh the way one looks at it in ParaView, headless.

    pvbatch render_mesh.py MESH.vtu OUT.png [--title TEXT] [options]

The mesh is cut by a plane through the centre of its bounding box (ParaView's
Clip with Crinkleclip = 1, so whole tetrahedra are shown, never cut ones),
drawn as Surface With Edges and coloured by the cell array RadiusRatio (3r/R)
with the fixed range [0.3, 1] and a colour legend. The full mesh's boundary
is drawn translucent, with its feature edges, for context. Fixed camera
(isometric-ish, from +x -y +z), 1200x900, white background, a title and a
line of mesh statistics.

Debian's ParaView renders through X only: without a DISPLAY the script
starts its own Xvfb (package xvfb) for the run and stops it at the end.

If the mesh has no RadiusRatio cell array it is computed with MeshQuality
(Verdict's tet radius ratio is R/(3r); we show its reciprocal 3r/R).
"""

import argparse
import math
import os
import shutil
import sys


_XVFB = None


def _start_xvfb():
    """Debian 12's ParaView 5.11 has only the X OpenGL render window: pvbatch
    aborts on the first render without an X server. Without a DISPLAY, start
    a private Xvfb (package xvfb) for this process. `-displayfd` makes Xvfb
    pick a free display number itself and report it only once it accepts
    connections: no race with other Xvfb users (xvfb-run -a has both races).
    No render window exists yet, so setting DISPLAY here is enough."""
    global _XVFB
    if os.environ.get("DISPLAY"):
        return
    exe = shutil.which("Xvfb")
    if exe is None:
        print("render_mesh: no DISPLAY and no Xvfb: rendering will fail (install xvfb)", file=sys.stderr)
        return
    import atexit
    import subprocess
    rfd, wfd = os.pipe()
    _XVFB = subprocess.Popen([exe, "-displayfd", str(wfd), "-screen", "0", "1600x1200x24",
                              "-nolisten", "tcp"], pass_fds=(wfd,),
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(wfd)
    with os.fdopen(rfd) as f:
        number = f.readline().strip()
    if not number.isdigit():
        _stop_xvfb()
        print("render_mesh: Xvfb failed to start", file=sys.stderr)
        return
    os.environ["DISPLAY"] = ":" + number
    atexit.register(_stop_xvfb)


def _stop_xvfb():
    global _XVFB
    if _XVFB is not None:
        _XVFB.terminate()
        try:
            _XVFB.wait(timeout=10)
        except Exception:
            _XVFB.kill()
            _XVFB.wait()
        _XVFB = None


if __name__ == "__main__":
    _start_xvfb()

from paraview.simple import (Calculator, Clip, ColorBy, CreateView, ExtractSurface,
                             FeatureEdges, GetColorTransferFunction, GetScalarBar,
                             MeshQuality, Render, SaveScreenshot, Show, Text,
                             XMLUnstructuredGridReader, servermanager)


def parse(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("mesh", help="tetrahedral mesh (.vtu, inline binary or ascii)")
    ap.add_argument("out", help="output .png")
    ap.add_argument("--title", default=None, help="annotation text (default: the file name)")
    ap.add_argument("--normal", type=float, nargs=3, default=(1.0, 0.0, 0.3),
                    help="clip plane normal (default 1 0 0.3); the plane goes through the volume centroid")
    ap.add_argument("--view", type=float, nargs=3, default=(1.0, -1.45, 0.9),
                    help="direction from the centre to the camera (default 1 -1.45 0.9)")
    ap.add_argument("--range", type=float, nargs=2, default=(0.3, 1.0), help="colour range (default 0.3 1)")
    ap.add_argument("--size", type=int, nargs=2, default=(1200, 900), help="image size (default 1200 900)")
    ap.add_argument("--bins", type=int, default=14,
                    help="discrete colour bins over the range (default 14: 0.05 wide; 0: continuous)")
    ap.add_argument("--no-stats", action="store_true", help="no statistics line under the title")
    ap.add_argument("--colors", type=int, default=256,
                    help="quantise the PNG to this many colours to keep it small (default 256; "
                         "0: keep true colour). Needs PIL (python3-pil).")
    return ap.parse_args(argv)


def fetch_stats(source, array):
    """(points, tets, mean and min of a cell array, volume centroid) of the
    mesh, fetched to the client (pvbatch runs serial: it is local)."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    data = servermanager.Fetch(source)
    values = vtk_to_numpy(data.GetCellData().GetArray(array))
    P = vtk_to_numpy(data.GetPoints().GetData()).astype(np.float64)
    cells = data.GetCells()
    conn = vtk_to_numpy(cells.GetConnectivityArray()).astype(np.int64)
    offs = vtk_to_numpy(cells.GetOffsetsArray()).astype(np.int64)
    tets = offs[:-1][np.diff(offs) == 4]
    X = P[np.stack([conn[tets + i] for i in range(4)], axis=1)]
    vol = np.abs(np.einsum("ij,ij->i", X[:, 1] - X[:, 0],
                           np.cross(X[:, 2] - X[:, 0], X[:, 3] - X[:, 0]))) / 6.0
    centroid = (X.mean(axis=1) * vol[:, None]).sum(axis=0) / max(vol.sum(), 1e-300)
    return (data.GetNumberOfPoints(), data.GetNumberOfCells(), float(np.mean(values)),
            float(np.min(values)), [float(c) for c in centroid])


def quantise(path, colors):
    """Rewrite the PNG with a palette of colors entries (no dithering): a
    meshed picture in true colour is 400-500 KB at 1200x900, ~150 KB so.
    Fast-octree keeps the 14 colours of the legend apart (median cut merged
    the two yellow bins)."""
    try:
        from PIL import Image
    except ImportError:
        print("render_mesh: PIL not found, PNG left in true colour", file=sys.stderr)
        return
    im = Image.open(path).convert("RGB")
    im.quantize(colors=colors, method=Image.Quantize.FASTOCTREE,
                dither=Image.Dither.NONE).save(path, optimize=True)


def main(argv):
    args = parse(argv)
    if not os.path.isfile(args.mesh):
        print(f"render_mesh: no such file: {args.mesh}", file=sys.stderr)
        return 1
    reader = XMLUnstructuredGridReader(FileName=[os.path.abspath(args.mesh)])
    reader.UpdatePipeline()
    info = reader.GetDataInformation()
    if info.GetNumberOfCells() == 0:
        print(f"render_mesh: {args.mesh}: no cells (unreadable, or appended-mode XML on "
              "Debian 12's expat?)", file=sys.stderr)
        return 1

    mesh = reader
    if reader.CellData.GetArray("RadiusRatio") is None:
        quality = MeshQuality(Input=reader)
        quality.TetQualityMeasure = "Radius Ratio"
        mesh = Calculator(Input=quality)
        mesh.AttributeType = "Cell Data"
        mesh.ResultArrayName = "RadiusRatio"
        mesh.Function = "1/Quality"
        mesh.UpdatePipeline()

    xmin, xmax, ymin, ymax, zmin, zmax = info.GetBounds()
    centre = [(xmin + xmax) / 2, (ymin + ymax) / 2, (zmin + zmax) / 2]
    npts, ncells, mean_rr, min_rr, centroid = fetch_stats(mesh, "RadiusRatio")
    diag = math.sqrt((xmax - xmin) ** 2 + (ymax - ymin) ** 2 + (zmax - zmin) ** 2)

    # the half of the mesh behind the plane, as seen from the camera, so the
    # crinkle cut faces the viewer. The plane goes through the volume centroid
    # (the box centre for a convex symmetric shape; inside the material for the
    # L-shape, whose box centre lies on its re-entrant face).
    clip = Clip(Input=mesh)
    clip.ClipType = "Plane"
    clip.ClipType.Origin = centroid
    clip.ClipType.Normal = list(args.normal)
    clip.Crinkleclip = 1
    clip.Invert = 1
    clip.UpdatePipeline()

    surface = ExtractSurface(Input=reader)
    edges = FeatureEdges(Input=surface)
    edges.BoundaryEdges = 0
    edges.ManifoldEdges = 0
    edges.NonManifoldEdges = 0
    edges.FeatureEdges = 1
    edges.FeatureAngle = 30.0

    view = CreateView("RenderView")
    view.ViewSize = list(args.size)
    view.OrientationAxesVisibility = 0
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.Background = [1.0, 1.0, 1.0]
    if hasattr(view, "BackgroundColorMode"):
        view.BackgroundColorMode = "Single Color"
    view.EnableRenderOnInteraction = 0

    # context: translucent boundary and its sharp edges
    ctx = Show(surface, view)
    ctx.Representation = "Surface"
    ctx.ColorArrayName = ["POINTS", ""]
    ctx.AmbientColor = ctx.DiffuseColor = [0.62, 0.66, 0.72]
    ctx.Opacity = 0.16
    ctx.Specular = 0.0
    fe = Show(edges, view)
    fe.ColorArrayName = ["POINTS", ""]
    fe.AmbientColor = fe.DiffuseColor = [0.15, 0.15, 0.15]
    fe.LineWidth = 1.5

    # the clipped mesh, coloured by radius ratio
    d = Show(clip, view)
    d.Representation = "Surface With Edges"
    ColorBy(d, ("CELLS", "RadiusRatio"))
    lut = GetColorTransferFunction("RadiusRatio")
    lut.ApplyPreset("Viridis (matplotlib)", True)
    lut.RescaleTransferFunction(args.range[0], args.range[1])
    lut.AutomaticRescaleRangeMode = "Never"
    if args.bins > 0:          # discrete bins, as in a printed figure
        lut.Discretize = 1
        lut.NumberOfTableValues = args.bins
    else:
        lut.Discretize = 0
    d.EdgeColor = [0.1, 0.1, 0.12]
    d.LineWidth = 1.0
    d.Specular = 0.1
    d.Ambient = 0.3            # keep the colours readable on the shaded faces
    d.Diffuse = 0.8
    d.Interpolation = "Flat"

    bar = GetScalarBar(lut, view)
    bar.Title = "radius ratio 3r/R"
    bar.ComponentTitle = ""
    bar.Orientation = "Vertical"
    bar.WindowLocation = "Any Location"
    bar.Position = [0.87, 0.14]
    bar.ScalarBarLength = 0.55
    bar.ScalarBarThickness = 18
    bar.TitleColor = bar.LabelColor = [0.0, 0.0, 0.0]
    bar.TitleFontSize = 20
    bar.LabelFontSize = 18
    bar.TitleBold = 0
    bar.RangeLabelFormat = "%.1f"
    bar.AutomaticLabelFormat = 0
    bar.LabelFormat = "%.1f"
    bar.UseCustomLabels = 1
    bar.CustomLabels = [0.4, 0.5, 0.6, 0.7, 0.8, 0.9]
    bar.AddRangeLabels = 1
    bar.DrawTickMarks = 1
    bar.Visibility = 1
    d.SetScalarBarVisibility(view, True)

    title = args.title if args.title is not None else os.path.basename(args.mesh)
    t = Text(Text=title)
    td = Show(t, view)
    td.WindowLocation = "Upper Left Corner"
    td.FontSize = 30
    td.Color = [0.0, 0.0, 0.0]
    if not args.no_stats:
        nshown = clip.GetDataInformation().GetNumberOfCells()
        s = Text(Text=f"{npts} vertices, {ncells} tetrahedra;  radius ratio mean {mean_rr:.3f}, "
                      f"min {min_rr:.3f}\nclipped by the plane n = ({args.normal[0]:g}, {args.normal[1]:g}, "
                      f"{args.normal[2]:g}) through the centroid ({nshown} whole tetrahedra shown)")
        sd = Show(s, view)
        sd.WindowLocation = "Lower Left Corner"
        sd.Justification = "Left"
        sd.FontSize = 18
        sd.Color = [0.25, 0.25, 0.25]

    # fixed camera: parallel projection from the --view direction, z up
    n = math.sqrt(sum(c * c for c in args.view))
    direction = [c / n for c in args.view]
    view.CameraFocalPoint = centre
    view.CameraPosition = [centre[i] + 3.0 * diag * direction[i] for i in range(3)]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraParallelProjection = 1
    view.CameraParallelScale = 0.43 * diag
    view.CenterOfRotation = centre
    Render(view)
    SaveScreenshot(os.path.abspath(args.out), view, ImageResolution=list(args.size),
                   TransparentBackground=0, CompressionLevel="9")
    if args.colors > 0:
        quantise(args.out, args.colors)
    print(f"render_mesh: wrote {args.out} ({os.path.getsize(args.out) // 1024} KB)")
    return 0


if __name__ == "__main__":
    status = main(sys.argv[1:])
    # Under Xvfb, ParaView's teardown of the X OpenGL context fails
    # (GLXBadContext) and turns a good run into exit status 1: leave at once.
    sys.stdout.flush()
    sys.stderr.flush()
    _stop_xvfb()
    os._exit(status)

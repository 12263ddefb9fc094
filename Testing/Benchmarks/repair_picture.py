# SPDX-License-Identifier: BSD-3-Clause
"""The README's picture of a repaired model: the input surface, the repaired
(and remeshed) boundary, and the mesh cut in half and coloured by radius
ratio, side by side, from one ODT Mesher run at its defaults.

    pvbatch Testing/Benchmarks/repair_picture.py --plugin build/lib/paraview-plugins/ODTMesh/ODTMesh.so \\
        --surface ../corpus/teapot.obj --out docs/images/wild_teapot.png

Prints what the run reported (the repair summary, the sizes, the quality)
so that the caption can quote it.
"""
import argparse

from paraview import simple, servermanager


def field(proxy, name):
    data = servermanager.Fetch(proxy)
    array = data.GetFieldData().GetAbstractArray(name)
    if array is None:
        return None
    return array.GetValue(0) if array.IsA("vtkStringArray") else array.GetTuple1(0)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--plugin", required=True)
    ap.add_argument("--surface", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--width", type=int, default=1500)
    ap.add_argument("--height", type=int, default=500)
    args = ap.parse_args()
    simple.LoadPlugin(args.plugin, remote=False, ns=vars(simple))
    raw = simple.OpenDataFile(args.surface)
    mesher = simple.ODTMesher(Input=raw)  # every default: SurfaceRepair Auto
    mesher.UpdatePipeline()
    for name in ("SurfaceRepairs", "SurfaceDistance", "InteriorPoints", "MeanRadiusRatio", "MinDihedralAngle",
                 "MaxDihedralAngle", "QualityMet"):
        print("%s: %s" % (name, field(mesher, name)))
    boundary = simple.OutputPort(mesher, 2)
    bounds = raw.GetDataInformation().GetBounds()
    centre = [(bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2, (bounds[4] + bounds[5]) / 2]
    clip = simple.Clip(Input=simple.OutputPort(mesher, 0))
    clip.ClipType = "Plane"
    clip.ClipType.Origin = centre
    clip.ClipType.Normal = [0.0, 0.0, 1.0]  # keeps z < centre: the cut faces the camera
    clip.Crinkleclip = 1  # whole tets, so that the cut shows them

    layout = simple.CreateLayout("repair")
    layout.SplitHorizontal(0, 1.0 / 3.0)  # cells 1 | 2
    layout.SplitHorizontal(2, 0.5)        # cell 2 -> 5 | 6
    cells = [1, 5, 6]
    views = []
    for title, source, colour in (("input", raw, None), ("repaired boundary", boundary, None),
                                  ("mesh (cut), radius ratio", clip, "RadiusRatio")):
        view = simple.CreateView("RenderView")
        layout.AssignView(cells[len(views)], view)
        view.OrientationAxesVisibility = 0
        view.Background = [1.0, 1.0, 1.0]
        try:
            view.UseColorPaletteForBackground = 0
        except AttributeError:
            pass
        rep = simple.Show(source, view)
        # The input's triangles are far too many to draw their edges.
        rep.SetRepresentationType("Surface" if source is raw else "Surface With Edges")
        rep.EdgeColor = [0.2, 0.2, 0.3]
        if colour:
            simple.ColorBy(rep, ("CELLS", colour))
            lut = simple.GetColorTransferFunction(colour)
            lut.ApplyPreset("Viridis (matplotlib)", True)
            lut.RescaleTransferFunction(0.3, 1.0)
        else:
            rep.ColorArrayName = ["POINTS", ""]
            rep.AmbientColor = rep.DiffuseColor = [0.85, 0.85, 0.8]
        text = simple.Text(Text=title)
        trep = simple.Show(text, view)
        trep.Color = [0.0, 0.0, 0.0]
        trep.FontSize = 14
        view.CameraPosition = [centre[0] + 1.0, centre[1] + 0.6, centre[2] + 1.2]
        view.CameraFocalPoint = centre
        view.CameraViewUp = [0.0, 1.0, 0.0]
        view.ResetCamera()
        views.append(view)
    # The same camera in all three.
    for view in views[1:]:
        view.CameraPosition = views[0].CameraPosition
        view.CameraFocalPoint = views[0].CameraFocalPoint
        view.CameraViewUp = views[0].CameraViewUp
        view.CameraParallelScale = views[0].CameraParallelScale
    simple.SaveScreenshot(args.out, layout, ImageResolution=[args.width, args.height])
    print("wrote", args.out)


if __name__ == "__main__":
    main()

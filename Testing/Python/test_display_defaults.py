# SPDX-License-Identifier: BSD-3-Clause
"""What ParaView shows by default for the plugin's outputs (pvbatch).

    pvbatch Testing/Python/test_display_defaults.py --plugin ODTMesh.so --data DATA_DIR

- ODTSizingField shows as a Slice in a render view (not as an outline);
- ODTMesher's convergence history has the unit-free columns RelativeEnergy
  (E/E0) and RelativeGradientNorm (|grad E|/|grad E0|): 1 on the first row,
  RelativeEnergy = Energy / first Energy on every row (to 1e-12), and the
  gradient's relative norm below 1 at the end of a converging L-BFGS run;
  in ParaView's stock Line Chart View they are drawn;
- the history port's preferred view is the plugin's "ODT Convergence Chart"
  (Plugin/ODTConvergenceChart.xml), whose defaults are the readable chart of
  issue 32: Energy alone against the Iteration column, on a log left axis,
  and whose series list names exactly the history's columns (the XML lists
  them, so a column added in the filter without it would fail here).
Prints one line per check; exits with status 1 if any fails.
"""
import argparse
import os
import sys

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from odt_test_support import check, summary  # noqa: E402

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("--data", required=True)
args = parser.parse_args()
LoadPlugin(args.plugin, remote=False, ns=globals())

surface = XMLPolyDataReader(FileName=[os.path.join(args.data, "cube_coarse.vtp")])
sizing = ODTSizingField(Input=surface)
sizing.Dimensions = [16, 16, 16]
display = Show(sizing, CreateView("RenderView"))
check(display.Representation == "Slice", "ODTSizingField shows as a Slice", display.Representation)

mesher = ODTMesher(Input=surface)
mesher.NumberOfInteriorPoints = 150
mesher.Optimizer = "LBFGS"
mesher.MaxIterations = 30
mesher.UpdatePipeline()
table = servermanager.Fetch(mesher, idx=1)
names = [table.GetColumnName(i) for i in range(table.GetNumberOfColumns())]
check("RelativeEnergy" in names and "RelativeGradientNorm" in names, "the history has RelativeEnergy and "
      "RelativeGradientNorm", str(names))
if "RelativeEnergy" in names:
    e = table.GetColumnByName("Energy")
    re_ = table.GetColumnByName("RelativeEnergy")
    rg = table.GetColumnByName("RelativeGradientNorm")
    n = table.GetNumberOfRows()
    check(re_.GetValue(0) == 1.0 and rg.GetValue(0) == 1.0, "first row: both 1")
    worst = max(abs(re_.GetValue(i) - e.GetValue(i) / e.GetValue(0)) for i in range(n))
    check(worst < 1e-12, "RelativeEnergy = Energy / first Energy on all %d rows (to 1e-12)" % n, "worst %g" % worst)
    check(rg.GetValue(n - 1) < 1.0 and re_.GetValue(n - 1) < 1.0, "both below 1 at the end",
          "%g, %g" % (re_.GetValue(n - 1), rg.GetValue(n - 1)))
chart = Show(OutputPort(mesher, 1), CreateView("XYChartView"))
visible = list(chart.SeriesVisibility)
check("RelativeEnergy" in visible and "RelativeGradientNorm" in visible, "the chart draws both", str(visible))

from paraview.modules.vtkRemotingViews import vtkSMParaViewPipelineControllerWithRendering  # noqa: E402
preferred = vtkSMParaViewPipelineControllerWithRendering().GetPreferredViewType(mesher.SMProxy, 1)
check(preferred == "ODTConvergenceChartView", "the history port opens in the ODT Convergence Chart", preferred)
view = CreateView("ODTConvergenceChartView")
history = Show(OutputPort(mesher, 1), view)
check(history.GetXMLName() == "ODTConvergenceChartRepresentation", "its representation is the plugin's",
      history.GetXMLName())
check(history.UseIndexForXAxis == 0 and history.XArrayName == "Iteration", "x axis: the Iteration column",
      "UseIndexForXAxis %s, XArrayName %s" % (history.UseIndexForXAxis, history.XArrayName))
check(view.LeftAxisLogScale == 1, "left axis: log scale", view.LeftAxisLogScale)
pairs = list(history.SeriesVisibility)
shown = [pairs[i] for i in range(0, len(pairs), 2) if pairs[i + 1] == "1"]
listed = [pairs[i] for i in range(0, len(pairs), 2)]
check(shown == ["Energy"], "series shown: Energy alone", str(shown))
check(sorted(listed) == sorted(names), "the series list is the history's columns", "%s vs %s" % (listed, names))
sys.exit(summary())

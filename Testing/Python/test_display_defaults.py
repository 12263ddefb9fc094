# SPDX-License-Identifier: BSD-3-Clause
"""What ParaView shows by default for the plugin's outputs (pvbatch).

    pvbatch Testing/Python/test_display_defaults.py --plugin ODTMesh.so --data DATA_DIR

- ODTSizingField shows as a Slice in a render view (not as an outline);
- ODTMesher's convergence history has the unit-free columns RelativeEnergy
  (E/E0) and RelativeGradientNorm (|grad E|/|grad E0|): 1 on the first row,
  RelativeEnergy = Energy / first Energy on every row (to 1e-12), and the
  gradient's relative norm below 1 at the end of a converging L-BFGS run;
  its chart (the default Line Chart View) draws them.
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
sys.exit(summary())

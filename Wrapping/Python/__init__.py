# SPDX-License-Identifier: BSD-3-Clause
"""The ODT Mesher's VTK classes for Python: graded tetrahedral meshes by
Optimal Delaunay Triangulation.

Works with ParaView's VTK (vtkmodules) in pvpython, pvbatch and the system
Python that has it (Debian: python3-paraview), without loading the ParaView
plugin::

    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    from odtmesh import vtkODTMesher, vtkODTMeshWriter

Classes: vtkODTMesher, vtkODTSizingField, vtkODTSurfaceRemesher (module
vtkFiltersODT) and vtkODTMeshWriter (module vtkIOODT).
"""
from .vtkFiltersODT import *  # noqa: F401,F403
from .vtkIOODT import *  # noqa: F401,F403

#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""The installed package works for a program outside the project.

    /usr/bin/python3 Testing/Install/test_install.py --build BUILD_DIR --consumer Testing/Install/consumer
        --data DATA_DIR --tmp DIR [--cmake cmake] [--pvpython pvpython]

Installs the build into a temporary prefix (cmake --install), checks the
layout (libraries in lib/, headers in include/odtmesh/ and none at the top of
include/, ODTMeshConfig.cmake, the plugin, odtmesh, the Python package), then
configures, builds and runs Testing/Install/consumer against that prefix
(find_package(ODTMesh), ODT::FiltersODT: vtkSTLReader -> vtkODTMesher ->
vtkODTMeshWriter), runs the installed odtmesh, loads the installed plugin in
pvpython and imports the installed Python package; each must use the
installed libraries, not the build tree's. Prints one line per check; exits
with status 1 if any fails.
"""
import argparse
import glob
import os
import re
import shutil
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
from odt_test_support import check, run, summary  # noqa: E402


def ldd_lines(path, name):
    p = run(["ldd", path])
    return [l for l in p.stdout.splitlines() if name in l]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", required=True)
    parser.add_argument("--consumer", required=True, help="the consumer project's source directory")
    parser.add_argument("--data", required=True)
    parser.add_argument("--tmp", required=True, help="directory for the prefix and the consumer build (emptied)")
    parser.add_argument("--cmake", default="cmake")
    parser.add_argument("--pvpython", default="pvpython")
    args = parser.parse_args()
    tmp = os.path.abspath(args.tmp)
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(tmp)
    prefix = os.path.join(tmp, "prefix")
    env = {k: v for k, v in os.environ.items() if k not in ("LD_LIBRARY_PATH", "PYTHONPATH", "PV_PLUGIN_PATH")}

    p = run([args.cmake, "--install", args.build, "--prefix", prefix], timeout=300)
    if not check(p.returncode == 0, "cmake --install into a temporary prefix", p.stderr.strip()[-300:]):
        return summary()

    # Layout.
    libs = sorted(os.path.basename(f) for f in glob.glob(os.path.join(prefix, "lib", "libvtk*ODT*.so*")))
    check(any(l.startswith("libvtkFiltersODT.so") for l in libs) and any(l.startswith("libvtkIOODT.so") for l in libs),
          "libraries in lib/", str(libs))
    headers = os.path.join(prefix, "include", "odtmesh")
    want = ["vtkODTMesher.h", "vtkODTSizingField.h", "vtkODTSurfaceRemesher.h", "vtkODTMeshWriter.h",
            "vtkFiltersODTModule.h", "vtkIOODTModule.h"]
    check(all(os.path.isfile(os.path.join(headers, h)) for h in want), "headers in include/odtmesh/",
          str(sorted(os.listdir(headers)) if os.path.isdir(headers) else "missing"))
    top = [f for f in os.listdir(os.path.join(prefix, "include")) if f.endswith(".h")]
    check(not top, "no headers at the top of include/", str(top))
    private = [f for f in os.listdir(headers) if f.startswith("odt")] if os.path.isdir(headers) else []
    check(not private, "no private (core, adaptor) headers installed", str(private))
    config = os.path.join(prefix, "lib", "cmake", "ODTMesh", "ODTMeshConfig.cmake")
    check(os.path.isfile(config), "lib/cmake/ODTMesh/ODTMeshConfig.cmake")
    plugin = os.path.join(prefix, "lib", "paraview-plugins", "ODTMesh", "ODTMesh.so")
    check(os.path.isfile(plugin), "the plugin in lib/paraview-plugins/ODTMesh/")
    odtmesh = os.path.join(prefix, "bin", "odtmesh")
    check(os.path.isfile(odtmesh), "bin/odtmesh")
    packages = glob.glob(os.path.join(prefix, "lib", "python3*", "dist-packages", "odtmesh", "__init__.py"))
    check(len(packages) == 1, "the Python package in lib/python3.X/dist-packages/odtmesh", str(packages))
    check(os.path.isfile(os.path.join(prefix, "share", "licenses", "ODTMesh", "LICENSE")), "the licence installed")

    # Installed binaries use the installed libraries.
    for path in (plugin, odtmesh):
        lines = ldd_lines(path, "vtkFiltersODT")
        check(len(lines) == 1 and prefix in lines[0], "%s links the installed libvtkFiltersODT" % os.path.basename(path),
              lines[0].strip() if lines else "not linked")

    # The consumer project.
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    from vtkmodules.vtkIOGeometry import vtkSTLWriter
    r = vtkXMLPolyDataReader()
    r.SetFileName(os.path.join(args.data, "cube_coarse.vtp"))
    stl = os.path.join(tmp, "cube.stl")
    w = vtkSTLWriter()
    w.SetInputConnection(r.GetOutputPort())
    w.SetFileName(stl)
    w.Write()
    build = os.path.join(tmp, "consumer-build")
    p = run([args.cmake, "-S", args.consumer, "-B", build, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
             "-DCMAKE_PREFIX_PATH=" + prefix], timeout=300, env=env)
    if not check(p.returncode == 0, "the consumer configures with find_package(ODTMesh)",
                 (p.stdout + p.stderr).strip()[-600:]):
        return summary()
    p = run([args.cmake, "--build", build, "-j", "2"], timeout=600, env=env)
    if not check(p.returncode == 0, "the consumer builds against ODT::FiltersODT", (p.stdout + p.stderr).strip()[-600:]):
        return summary()
    consumer = os.path.join(build, "consumer")
    lines = ldd_lines(consumer, "vtkFiltersODT")
    check(len(lines) == 1 and prefix in lines[0], "the consumer links the installed libvtkFiltersODT",
          lines[0].strip() if lines else "not linked")
    out = os.path.join(tmp, "consumer.msh")
    p = run([consumer, stl, out], env=env)
    m = re.search(r"tetrahedra (\d+)", p.stdout)
    check(p.returncode == 0 and m is not None and int(m.group(1)) > 0,
          "the consumer meshes the STL cube (vtkSTLReader -> vtkODTMesher -> vtkODTMeshWriter)",
          (p.stdout + p.stderr).strip()[-300:])
    if m and os.path.isfile(out):
        text = open(out).read()
        tets = sum(int(b) for b in re.findall(r"^3 \d+ 4 (\d+)$", text, re.MULTILINE))
        check(text.startswith("$MeshFormat\n4.1") and tets == int(m.group(1)),
              "its .msh (Gmsh 4.1) has the %s tetrahedra" % m.group(1), "got %d" % tets)

    # The installed program, plugin and Python package.
    p = run([odtmesh, stl, "--points", "100", "--optimizer", "lbfgs", "--max-iterations", "3",
             "-o", os.path.join(tmp, "installed.vtu")], env=env)
    check(p.returncode == 0, "the installed odtmesh runs", p.stderr.strip()[-300:])
    script = os.path.join(tmp, "load_plugin.py")
    with open(script, "w") as f:
        f.write("from paraview.simple import *\n"
                "LoadPlugin(%r, remote=False, ns=globals())\n"
                "m = ODTMesher(Input=XMLPolyDataReader(FileName=[%r]))\n"
                "m.NumberOfInteriorPoints = 50\nm.MaxIterations = 2\nm.Optimizer = 'LBFGS'\nm.UpdatePipeline()\n"
                "print('cells', m.GetDataInformation().GetNumberOfCells())\n"
                % (plugin, os.path.join(args.data, "cube_coarse.vtp")))
    p = run([args.pvpython, script], env=env, timeout=120)
    m = re.search(r"cells (\d+)", p.stdout)
    check(p.returncode == 0 and m is not None and int(m.group(1)) > 0, "pvpython loads the installed plugin and meshes",
          (p.stdout + p.stderr).strip()[-300:])
    site = os.path.dirname(os.path.dirname(packages[0])) if packages else prefix
    p = run([sys.executable, "-c", "import odtmesh; m = odtmesh.vtkODTMesher(); print(odtmesh.__file__); "
             "print(odtmesh.vtkODTMeshWriter.FormatFromFileName('a.msh'))"], env=dict(env, PYTHONPATH=site))
    check(p.returncode == 0 and p.stdout.startswith(site), "the installed Python package imports (from the prefix)",
          (p.stdout + p.stderr).strip()[-300:])
    return summary()


if __name__ == "__main__":
    sys.exit(main())

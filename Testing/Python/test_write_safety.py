#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""No lost or truncated files: odtmesh's output rules.

    /usr/bin/python3 Testing/Python/test_write_safety.py --odtmesh PATH/odtmesh --data DATA_DIR --tmp DIR

Checks that odtmesh
- refuses an unknown output extension and --msh22 without .msh (usage
  error, status 2), and a missing output directory (status 1);
- refuses output paths that are an input (-o = the surface, also through
  another spelling or a symbolic link; -o = the density grid; --history =
  -o, the surface or the density grid) with status 2, leaving the input
  byte for byte as it was;
- on a full filesystem (a 16 KiB tmpfs, mounted when running as root;
  skipped with a message otherwise) exits with status 1 and "No space left
  on device" for the .vtu, .msh, .exo and the history, leaves an existing
  file untouched, creates no file and leaves no temporary file;
- writing the history to /dev/full (a device: written in place) fails the
  same way and leaves /dev/full a device;
- replacing a file keeps its permissions, and writing through a symbolic
  link replaces the linked file and keeps the link.
Prints one line per check; exits with status 1 if any fails.
"""
import argparse
import hashlib
import os
import shutil
import stat
import subprocess
import sys
import traceback

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.vtkIOLegacy import vtkPolyDataWriter

from odt_test_support import check, run, summary

FAST = ["--points", "150", "--optimizer", "lbfgs", "--max-iterations", "3", "--no-sliver-perturbation"]
TMPFS_SIZE = "16k"  # smaller than any mesh below (the smallest, the .msh, is about 50 KB)


def digest(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def expect_error(odtmesh, argv, code, mention, what, keep=()):
    """Runs odtmesh, expecting status `code`, one 'odtmesh: error:' line mentioning `mention`, and the files
    in `keep` unchanged."""
    before = {p: digest(p) for p in keep}
    p = run([odtmesh] + argv)
    lines = [l for l in p.stderr.splitlines() if l.strip() and not l.startswith("odtmesh: progress:")]
    check(p.returncode == code, "%s: exit status %d" % (what, code), "status %d" % p.returncode)
    check(len(lines) == 1 and lines[0].startswith("odtmesh: error:") and mention in lines[0],
          "%s: one error line mentioning %r" % (what, mention), repr(p.stderr.strip()[-300:]))
    for path, d in before.items():
        check(os.path.exists(path) and digest(path) == d, "%s: %s unchanged" % (what, os.path.basename(path)))
    return p


def test_usage_and_collisions(args, tmp):
    cube = os.path.join(args.data, "cube_coarse.vtp")
    # A legacy .vtk surface: an input that a mesh format could overwrite.
    r = vtkXMLPolyDataReader()
    r.SetFileName(cube)
    r.Update()
    surface = os.path.join(tmp, "surface.vtk")
    w = vtkPolyDataWriter()
    w.SetInputData(r.GetOutput())
    w.SetFileName(surface)
    w.Write()
    grid = os.path.join(tmp, "grid.vtu")  # an XML image under a mesh extension
    shutil.copy(os.path.join(args.data, "cube_fig8_density.vti"), grid)
    link = os.path.join(tmp, "link.vtk")
    os.symlink(surface, link)
    out = os.path.join(tmp, "out.vtu")

    expect_error(args.odtmesh, [cube, "-o", os.path.join(tmp, "out.stl")], 2, "unknown mesh format '.stl'",
                 "-o with an unknown extension")
    check(not os.path.exists(os.path.join(tmp, "out.stl")), "unknown extension: no file written")
    expect_error(args.odtmesh, [cube, "--msh22", "-o", out], 2, "--msh22", "--msh22 with a .vtu")
    expect_error(args.odtmesh, [cube, "-o", os.path.join(tmp, "no_such_dir", "out.vtu")] + FAST, 1, "no_such_dir",
                 "-o in a missing directory")
    expect_error(args.odtmesh, [surface, "-o", surface] + FAST, 2, "is the input surface", "-o = the input",
                 keep=[surface])
    spelled = os.path.join(tmp, ".", "..", os.path.basename(tmp), "surface.vtk")
    expect_error(args.odtmesh, [surface, "-o", spelled] + FAST, 2, "is the input surface",
                 "-o = the input, spelled differently", keep=[surface])
    expect_error(args.odtmesh, [surface, "-o", link] + FAST, 2, "is the input surface",
                 "-o = a symbolic link to the input", keep=[surface])
    expect_error(args.odtmesh, [cube, "--density", grid, "-o", grid] + FAST, 2, "is the density grid",
                 "-o = the density grid", keep=[grid])
    expect_error(args.odtmesh, [cube, "--history", out, "-o", out] + FAST, 2, "is also the -o file",
                 "--history = -o")
    check(not os.path.exists(out), "--history = -o: no file written")
    expect_error(args.odtmesh, [surface, "--history", surface, "-o", out] + FAST, 2, "is the input surface",
                 "--history = the input", keep=[surface])
    expect_error(args.odtmesh, [cube, "--density", grid, "--history", grid, "-o", out] + FAST, 2,
                 "is the density grid", "--history = the density grid", keep=[grid])

    # Replacing keeps the mode; a link is followed, not replaced.
    target = os.path.join(tmp, "kept.vtu")
    with open(target, "w") as f:
        f.write("old")
    os.chmod(target, 0o640)
    p = run([args.odtmesh, cube, "-o", target] + FAST)
    check(p.returncode == 0 and digest(target) != hashlib.sha256(b"old").hexdigest(), "overwriting a file: exit 0, new "
          "content", p.stderr.strip()[-200:])
    check(stat.S_IMODE(os.stat(target).st_mode) == 0o640, "overwriting keeps the file's mode 0640",
          oct(stat.S_IMODE(os.stat(target).st_mode)))
    mesh_link = os.path.join(tmp, "mesh_link.vtu")
    os.symlink(target, mesh_link)
    p = run([args.odtmesh, cube, "--seed", "7", "-o", mesh_link] + FAST)
    check(p.returncode == 0 and os.path.islink(mesh_link) and os.path.realpath(mesh_link) == os.path.realpath(target),
          "writing through a symbolic link keeps the link, replaces its file")
    leftovers = [f for f in os.listdir(tmp) if f.startswith(".")]
    check(not leftovers, "no temporary files left", str(leftovers))


def test_dev_full(args, tmp):
    cube = os.path.join(args.data, "cube_coarse.vtp")
    if not os.path.exists("/dev/full"):
        print("SKIP: /dev/full does not exist")
        return
    out = os.path.join(tmp, "devfull.vtu")
    expect_error(args.odtmesh, [cube, "--history", "/dev/full", "-o", out] + FAST, 1, "No space left on device",
                 "--history /dev/full")
    check(stat.S_ISCHR(os.stat("/dev/full").st_mode), "/dev/full is still a character device")


def test_full_filesystem(args, tmp):
    cube = os.path.join(args.data, "cube_coarse.vtp")
    mnt = os.path.join(tmp, "full")
    os.makedirs(mnt)
    if os.geteuid() != 0:
        print("SKIP: the full-filesystem checks mount a tmpfs, which needs root (CI runs as root)")
        return
    p = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=" + TMPFS_SIZE, "tmpfs", mnt], stderr=subprocess.PIPE,
                       universal_newlines=True)
    if p.returncode != 0:
        print("SKIP: cannot mount a tmpfs (%s)" % p.stderr.strip())
        return
    try:
        old = os.path.join(mnt, "mesh.vtu")
        with open(old, "w") as f:
            f.write("an older mesh")
        for name in ("mesh.vtu", "mesh.msh", "mesh.exo"):
            path = os.path.join(mnt, name)
            existed = os.path.exists(path)
            expect_error(args.odtmesh, [cube, "-o", path] + FAST, 1, "No space left on device",
                         "full filesystem, -o %s" % name, keep=[path] if existed else [])
            if not existed:
                check(not os.path.exists(path), "full filesystem, -o %s: no file created" % name)
        # The history after a mesh written elsewhere, on a filesystem filled up first.
        fd = os.open(os.path.join(mnt, "filler"), os.O_WRONLY | os.O_CREAT)
        try:
            while os.write(fd, b"\0" * 4096) > 0:
                pass
        except OSError:
            pass
        os.close(fd)
        history = os.path.join(mnt, "history.csv")
        expect_error(args.odtmesh, [cube, "--history", history, "-o", os.path.join(tmp, "elsewhere.vtu")] + FAST, 1,
                     "No space left on device", "full filesystem, --history")
        check(not os.path.exists(history), "full filesystem, --history: no file created")
        leftovers = [f for f in os.listdir(mnt) if f.startswith(".")]
        check(not leftovers, "full filesystem: no temporary files left", str(leftovers))
    finally:
        subprocess.run(["umount", mnt])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--odtmesh", required=True)
    parser.add_argument("--data", required=True)
    parser.add_argument("--tmp", required=True, help="directory for the files (emptied first)")
    args = parser.parse_args()
    args.odtmesh = os.path.abspath(args.odtmesh)
    args.data = os.path.abspath(args.data)
    tmp = os.path.abspath(args.tmp)
    if os.path.ismount(os.path.join(tmp, "full")):
        subprocess.run(["umount", os.path.join(tmp, "full")])
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(tmp)
    for name, fn in (("usage and collisions", test_usage_and_collisions), ("/dev/full", test_dev_full),
                     ("full filesystem", test_full_filesystem)):
        try:
            fn(args, tmp)
        except Exception:  # noqa: BLE001
            traceback.print_exc()
            check(False, "%s checks ran without a Python exception" % name)
    return summary()


if __name__ == "__main__":
    sys.exit(main())

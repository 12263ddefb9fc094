#!/usr/bin/python3
"""Quality distributions of tetrahedral meshes, side by side, as in the
paper's Figures 6, 11 and 17.

    /usr/bin/python3 histograms.py --out OUT.png LABEL=MESH.vtu [LABEL=MESH.vtu ...]

Left: the dihedral angles (all 6 per tetrahedron, computed from the points;
0..180 degrees, 2-degree bins). Right: the radius ratio 3r/R (the cell array
RadiusRatio when the file has it, else computed; 0..1, 0.02 bins). One step
histogram per mesh, normalised to fractions (each curve sums to 1). The
legend gives the min/max dihedral angle and the mean radius ratio.

Headless (matplotlib's Agg backend). Use Debian's /usr/bin/python3, which has
vtkmodules (python3-paraview), numpy and matplotlib.
"""

import argparse
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.dont_write_bytecode = True        # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mesh_tools  # noqa: E402

REGULAR_DIHEDRAL = np.degrees(np.arccos(1.0 / 3.0))   # 70.53 degrees
COLOURS = ["#1f5fa8", "#d0562a", "#2a9d4b", "#7b3fa0", "#8c6d1f", "#333333"]


def parse(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True, help="output image (.png)")
    ap.add_argument("--title", default=None, help="figure title")
    ap.add_argument("--dihedral-bin", type=float, default=2.0, help="dihedral bin width in degrees (default 2)")
    ap.add_argument("--ratio-bin", type=float, default=0.02, help="radius ratio bin width (default 0.02)")
    ap.add_argument("--logy", action="store_true", help="logarithmic fractions (shows the sliver tails)")
    ap.add_argument("--width", type=float, default=12.0, help="figure width in inches at 100 dpi (default 12)")
    ap.add_argument("--height", type=float, default=4.6, help="figure height in inches (default 4.6)")
    ap.add_argument("meshes", nargs="+", metavar="LABEL=MESH.vtu")
    args = ap.parse_args(argv)
    items = []
    for m in args.meshes:
        if "=" not in m:
            ap.error(f"expected LABEL=MESH.vtu, got {m!r}")
        label, path = m.split("=", 1)
        items.append((label, path))
    return args, items


def load(path):
    P, T, cells = mesh_tools.read_vtu(path)
    if len(T) == 0:
        raise RuntimeError(f"{path}: no tetrahedra")
    q = mesh_tools.tet_quality(P, T)
    rr = cells.get("RadiusRatio")
    rr = q["RadiusRatio"] if rr is None else np.asarray(rr, dtype=np.float64)
    return {"dihedral": q["Dihedral"].ravel(), "rr": rr, "vertices": len(np.unique(T)), "tets": len(T)}


def main(argv):
    args, items = parse(argv)
    try:
        data = [(label, load(path)) for label, path in items]
    except (RuntimeError, OSError) as e:
        print(f"histograms: error: {e}", file=sys.stderr)
        return 1

    plt.rcParams.update({"font.size": 11, "axes.spines.top": False, "axes.spines.right": False})
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(args.width, args.height), dpi=100)
    dbins = np.arange(0.0, 180.0 + 1e-9, args.dihedral_bin)
    rbins = np.arange(0.0, 1.0 + 1e-9, args.ratio_bin)
    for i, (label, d) in enumerate(data):
        c = COLOURS[i % len(COLOURS)]
        dh, rr = d["dihedral"], d["rr"]
        ax1.hist(dh, bins=dbins, weights=np.full(len(dh), 1.0 / len(dh)), histtype="step",
                 linewidth=1.6, color=c,
                 label=f"{label}: min {dh.min():.1f}°, max {dh.max():.1f}°")
        ax2.hist(np.clip(rr, 0.0, 1.0), bins=rbins, weights=np.full(len(rr), 1.0 / len(rr)),
                 histtype="step", linewidth=1.6, color=c,
                 label=f"{label}: mean {rr.mean():.3f}, min {rr.min():.3f}")
        print(f"histograms: {label:<12s} {d['vertices']} vertices, {d['tets']} tets, dihedral "
              f"{dh.min():.2f}..{dh.max():.2f} deg, radius ratio mean {rr.mean():.4f} min {rr.min():.4f}")

    ax1.axvline(REGULAR_DIHEDRAL, color="0.55", linestyle=":", linewidth=1.2,
                label=f"regular tetrahedron ({REGULAR_DIHEDRAL:.1f}°)")
    ax1.set_xlim(0, 180)
    ax1.set_xticks(np.arange(0, 181, 30))
    ax1.set_xlabel("dihedral angle (degrees)")
    ax1.set_ylabel(f"fraction of dihedral angles per {args.dihedral_bin:g}° bin")
    ax1.set_title("dihedral angles")
    ax2.set_xlim(0, 1)
    ax2.set_xlabel("radius ratio 3r/R")
    ax2.set_ylabel(f"fraction of tetrahedra per {args.ratio_bin:g} bin")
    ax2.set_title("radius ratio")
    for ax in (ax1, ax2):
        if args.logy:
            ax.set_yscale("log")
        else:   # headroom for the legend above the peaks
            ax.set_ylim(0, 1.4 * ax.get_ylim()[1])
        ax.grid(True, color="0.9", linewidth=0.8)
        ax.set_axisbelow(True)
    for ax, loc in ((ax1, "upper right"), (ax2, "upper left")):
        leg = ax.legend(loc=loc, fontsize=9.5, frameon=True, fancybox=False, framealpha=0.92)
        leg.get_frame().set_edgecolor("none")
    if args.title:
        fig.suptitle(args.title, fontsize=13)
    fig.tight_layout()
    fig.savefig(args.out, dpi=100)
    plt.close(fig)
    print(f"histograms: wrote {args.out} ({os.path.getsize(args.out) // 1024} KB)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

#!/usr/bin/python3
"""Convergence of one odtmesh run, from its --history CSV.

    /usr/bin/python3 plot_convergence.py HISTORY.csv --out OUT.png [--title TEXT]

Top: the ODT energy against the iteration (linear, with a zoom on the
annealing rounds); bottom: the gradient norm (log scale). Thin vertical lines
mark the round changes (round 0: the local L-BFGS phase; 1..M: the annealing
rounds of global ODT, rejected ones shaded; M + 1: the final L-BFGS
iterations from the best state). Columns used: Iteration, Round, Energy,
GradientNorm, Accepted.

Headless (matplotlib's Agg backend); /usr/bin/python3 or any python with
numpy and matplotlib.
"""

import argparse
import csv
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ENERGY_COLOUR = "#1f5fa8"
GRADIENT_COLOUR = "#d0562a"


def read_history(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    need = ("Iteration", "Round", "Energy", "GradientNorm")
    if not rows or any(k not in rows[0] for k in need):
        raise RuntimeError(f"{path}: expected the columns {', '.join(need)}")
    h = {k: np.array([float(r[k]) for r in rows]) for k in rows[0] if k in
         ("Iteration", "Round", "Energy", "GradientNorm", "Accepted", "ConnectivityChanges", "Seconds")}
    if "Accepted" not in h:
        h["Accepted"] = np.ones(len(rows))
    return h


def round_spans(it, rnd):
    """[(round, first iteration, last iteration)] in order."""
    spans = []
    start = 0
    for i in range(1, len(rnd) + 1):
        if i == len(rnd) or rnd[i] != rnd[start]:
            spans.append((int(rnd[start]), it[start], it[i - 1], start, i))
            start = i
    return spans


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("history", help="CSV written by odtmesh --history")
    ap.add_argument("--out", required=True, help="output image (.png)")
    ap.add_argument("--title", default=None)
    args = ap.parse_args(argv)
    try:
        h = read_history(args.history)
    except (RuntimeError, OSError, ValueError) as e:
        print(f"plot_convergence: error: {e}", file=sys.stderr)
        return 1
    it, rnd, E, G, acc = h["Iteration"], h["Round"], h["Energy"], h["GradientNorm"], h["Accepted"]
    spans = round_spans(it, rnd)
    last_round = int(rnd.max())
    annealing = [s for s in spans if 0 < s[0] < last_round] if last_round > 1 else []

    plt.rcParams.update({"font.size": 11, "axes.spines.top": False, "axes.spines.right": False})
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(12, 8), dpi=100, sharex=True,
                                   gridspec_kw={"height_ratios": [1.15, 1]})

    for ax in (ax1, ax2):
        for r, a, b, i0, i1 in spans[1:]:
            ax.axvline(a - 0.5, color="0.75", linewidth=0.7, zorder=0)
        for r, a, b, i0, i1 in annealing:
            if not acc[i0:i1].all():
                ax.axvspan(a - 0.5, b + 0.5, color="#f3d6d0", alpha=0.6, linewidth=0, zorder=0)
        ax.grid(True, axis="y", color="0.92", linewidth=0.8)

    ax1.plot(it, E, color=ENERGY_COLOUR, linewidth=1.4)
    ax1.set_ylabel("ODT energy")
    ax2.semilogy(it, G, color=GRADIENT_COLOUR, linewidth=1.2)
    ax2.set_ylabel("gradient norm")
    ax2.set_xlabel("iteration")
    ax2.set_xlim(it[0], it[-1])

    # phase labels on the gradient panel
    def label(x, text):
        ax2.text(x, 1.01, text, transform=ax2.get_xaxis_transform(), ha="center", va="bottom",
                 fontsize=9, color="0.35")
    label((spans[0][1] + spans[0][2]) / 2, "local L-BFGS")
    if annealing:
        rejected = sum(1 for s in annealing if not acc[s[3]:s[4]].all())
        label((annealing[0][1] + annealing[-1][2]) / 2,
              f"{len(annealing)} annealing rounds ("
              + (f"{rejected} rejected, shaded)" if rejected else "all accepted)"))
    if last_round > 1 and spans[-1][0] == last_round:
        ax2.annotate("final", xy=(spans[-1][1], 1.0), xycoords=("data", "axes fraction"),
                     xytext=(-4, 4), textcoords="offset points", ha="right", fontsize=9, color="0.35")

    # zoom on the annealing part of the energy curve
    if annealing:
        i0 = annealing[0][3]
        e_zoom = E[i0:]
        inset = ax1.inset_axes([0.42, 0.38, 0.56, 0.58])
        for r, a, b, j0, j1 in spans[1:]:
            inset.axvline(a - 0.5, color="0.8", linewidth=0.6, zorder=0)
        for r, a, b, j0, j1 in annealing:
            if not acc[j0:j1].all():
                inset.axvspan(a - 0.5, b + 0.5, color="#f3d6d0", alpha=0.6, linewidth=0, zorder=0)
        inset.plot(it[i0:], e_zoom, color=ENERGY_COLOUR, linewidth=1.0)
        # best accepted energy so far (end of each accepted round)
        ends = [(s[2], E[s[4] - 1]) for s in annealing if acc[s[3]:s[4]].all()]
        if ends:
            inset.plot([x for x, _ in ends], [y for _, y in ends], "o", color=ENERGY_COLOUR,
                       markersize=3, label="end of an accepted round")
            inset.legend(loc="upper right", fontsize=8, frameon=False)
        lo, hi = e_zoom.min(), np.percentile(e_zoom, 99)
        pad = 0.08 * (hi - lo if hi > lo else abs(lo) * 1e-3 + 1e-30)
        inset.set_ylim(lo - pad, hi + pad)
        inset.set_xlim(it[i0], it[-1])
        inset.tick_params(labelsize=8)
        inset.set_title("annealing rounds and final L-BFGS (zoom)", fontsize=9)
        for sp in ("top", "right"):
            inset.spines[sp].set_visible(True)

    print(f"plot_convergence: {len(it)} rows, {len(annealing)} annealing rounds, energy "
          f"{E[0]:.6g} -> {E[-1]:.6g}, gradient norm {G[0]:.3g} -> {G[-1]:.3g}")
    if args.title:
        fig.suptitle(args.title, fontsize=13)
    fig.tight_layout()
    fig.savefig(args.out, dpi=100)
    plt.close(fig)
    print(f"plot_convergence: wrote {args.out} ({os.path.getsize(args.out) // 1024} KB)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

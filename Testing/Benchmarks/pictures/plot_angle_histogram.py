"""Plot the smallest-angle histograms written by odt_remesh_benchmark --histogram.

    python3 plot_angle_histogram.py OUT.png TITLE FILE.csv [TITLE FILE.csv ...]

One panel per CSV (BinStart, BinEnd, Input, Remeshed): the share of
triangles whose smallest angle falls in each 5° bin, before and after.
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(argv):
    out, pairs = argv[0], list(zip(argv[1::2], argv[2::2]))
    fig, axes = plt.subplots(1, len(pairs), figsize=(5.5 * len(pairs), 3.6), squeeze=False)
    for ax, (title, path) in zip(axes[0], pairs):
        rows = list(csv.DictReader(open(path)))
        left = [float(r["BinStart"]) for r in rows]
        for key, colour, shift in (("Input", "#4c72b0", 0.0), ("Remeshed", "#dd8452", 2.5)):
            counts = [float(r[key]) for r in rows]
            total = sum(counts) or 1.0
            ax.bar([x + shift for x in left], [100.0 * c / total for c in counts], width=2.5, align="edge",
                   color=colour, label="%s (%d triangles)" % (key.lower(), total))
        ax.set_xlim(0, 60)
        ax.set_xlabel("smallest angle of the triangle (degrees)")
        ax.set_ylabel("% of triangles")
        ax.set_title(title)
        ax.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print("wrote", out)


if __name__ == "__main__":
    main(sys.argv[1:])

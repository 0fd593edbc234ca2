#!/usr/bin/env python3
"""Draws vcrf plot's figures with matplotlib from the CSV files vcrf plot writes.

Usage: vcrf_plot.py CONTACTS.csv HEIGHT_MAP.csv|- CONTACTS_PNG HEIGHT_MAP_PNG|- TITLE
Writes CONTACTS_PNG (the paper's Figure 10: p1 and p2 of the chosen passes in the XY plane, and the
histogram of |p1 - p2|) and, unless the map is '-', HEIGHT_MAP_PNG (a heat map of the simulated height
of the machined surface above the design surface). vcrf plot passes temporary names, renamed into its
--out-dir once every figure is drawn.
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import ListedColormap, SymLogNorm  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402
from matplotlib.ticker import FuncFormatter  # noqa: E402


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def as_float(text):
    return float(text) if text != "" else None


def contacts_figure(rows, out, title):
    p1x = [float(r["p1_x"]) for r in rows]
    p1y = [float(r["p1_y"]) for r in rows]
    p2 = [r for r in rows if r["p2_x"] != ""]
    xs = p1x + [float(r["p2_x"]) for r in p2]
    ys = p1y + [float(r["p2_y"]) for r in p2]
    # The XY panel as wide as the contacts' extent (equal axes) so that it fills its share of the
    # figure; the histogram takes the rest.
    width, height = max(xs) - min(xs), max(ys) - min(ys)
    aspect = min(max((width + 0.1 * height + 1) / (height + 0.1 * width + 1), 0.25), 3.0)
    fig, (ax_xy, ax_hist) = plt.subplots(1, 2, figsize=(5.5 * aspect + 6, 6.0),
                                         gridspec_kw={"width_ratios": [aspect, 1.0]})
    passes = sorted({int(r["pass"]) for r in rows})
    for p in passes:
        mine = [r for r in rows if int(r["pass"]) == p]
        ax_xy.plot([float(r["p1_x"]) for r in mine], [float(r["p1_y"]) for r in mine], "o", ms=3,
                   label=f"pass {p}: p1")
        with_p2 = [r for r in mine if r["p2_x"] != ""]
        ax_xy.plot([float(r["p2_x"]) for r in with_p2], [float(r["p2_y"]) for r in with_p2], "x", ms=4,
                   label=f"pass {p}: p2")
    ax_xy.set_xlabel("x (mm)")
    ax_xy.set_ylabel("y (mm)")
    ax_xy.set_aspect("equal", adjustable="box")
    ax_xy.set_title("contact points")
    ax_xy.legend(fontsize="small", loc="best")
    distances = [float(r["distance"]) for r in rows if r["distance"] != ""]
    ax_hist.hist(distances, bins=30, color="tab:blue", edgecolor="white")
    ax_hist.set_xlabel("|p1 - p2| (mm)")
    ax_hist.set_ylabel("positions")
    ax_hist.set_title(f"distance between the contacts\n({len(distances)} of {len(rows)} positions with p2)")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(out, format="png", dpi=120)  # out: vcrf's temporary name, renamed when all is drawn
    plt.close(fig)


def height_map_figure(rows, out, title):
    """The height of the machined surface above the design. Colours: a symmetric logarithmic scale
    about zero (linear within LINEAR_MM of it), red for material left, blue for gouges, so that a
    2 um chord mark and a 0.5 mm ridge look as different as they are. The scallop is judged in the
    machined region only (docs/simulation.md); the rest of what the tool swept is drawn grey, and
    where there is no surface, white. The title's figures are verify --simulate's: the largest scallop
    in the machined region, the deepest gouge anywhere the tool passed."""
    linear_mm = 1e-3
    xs = sorted({float(r["x"]) for r in rows})
    ys = sorted({float(r["y"]) for r in rows})
    ix = {x: i for i, x in enumerate(xs)}
    iy = {y: j for j, y in enumerate(ys)}
    nan = float("nan")
    inside = [[nan] * len(xs) for _ in ys]
    outside = [[nan] * len(xs) for _ in ys]
    scallop, gouge = None, None
    for r in rows:
        h = as_float(r["height"])
        if h is None:
            continue
        i, j = ix[float(r["x"])], iy[float(r["y"])]
        if r["covered"] == "1":
            inside[j][i] = h
            scallop = h if scallop is None else max(scallop, h)
        else:
            outside[j][i] = 1.0
        if -h > 0:
            gouge = -h if gouge is None else max(gouge, -h)
    fig, ax = plt.subplots(figsize=(8.5, 7))
    extent = (xs[0], xs[-1], ys[0], ys[-1]) if len(xs) > 1 and len(ys) > 1 else None
    ax.imshow(outside, origin="lower", extent=extent, cmap=ListedColormap(["0.55"]), vmin=0, vmax=2)
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    handles = [Patch(facecolor="0.55", label="swept, outside the machined region (no scallop judged)"),
               Patch(facecolor="white", edgecolor="0.5", label="no surface / not under the tool")]
    if scallop is None:
        ax.text(0.5, 0.5, "no grid point of the height map is in the machined region\n"
                "(between the first and the last pass's contacts, within every pass's contacts):\n"
                "nothing to judge for scallops; try a finer --grid or more passes",
                transform=ax.transAxes, ha="center", va="center", fontsize=10,
                bbox={"facecolor": "white", "edgecolor": "0.3"})
        print("vcrf_plot.py: no grid point is in the machined region: the height map shows none", file=sys.stderr)
    else:
        extreme = max(abs(scallop), gouge or 0.0, 10 * linear_mm)
        norm = SymLogNorm(linthresh=linear_mm, linscale=1.0, vmin=-extreme, vmax=extreme, base=10)
        image = ax.imshow(inside, origin="lower", extent=extent, cmap="coolwarm", norm=norm)
        bar = fig.colorbar(image, ax=ax, label="height of the machined surface above the design (mm)\n"
                           f"symmetric log scale, linear within ±{linear_mm:g} mm")
        bar.ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.1), fontsize="small", ncol=1)
    scallop_text = "none in the machined region" if scallop is None else f"{scallop:.4g} mm"
    gouge_text = "none" if gouge is None else f"{gouge:.4g} mm"
    ax.set_title(f"{title}\nlargest scallop {scallop_text}, deepest gouge {gouge_text} (as verify --simulate)",
                 fontsize="medium")
    fig.tight_layout()
    fig.savefig(out, format="png", dpi=120)
    plt.close(fig)


def main():
    if len(sys.argv) != 6:
        print(__doc__, file=sys.stderr)
        return 2
    contacts, height_map, contacts_png, height_map_png, title = sys.argv[1:]
    contacts_figure(read_rows(contacts), contacts_png, title)
    if height_map != "-":
        height_map_figure(read_rows(height_map), height_map_png, title)
    return 0


if __name__ == "__main__":
    sys.exit(main())

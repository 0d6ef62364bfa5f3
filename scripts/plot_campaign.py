#!/usr/bin/env python3
"""Plots of `bondc campaign CAMPAIGN` (python3 and matplotlib only).

Usage: plot_campaign.py DIR

Reads DIR/results.csv (one row per run: run, status, the dimension columns,
the metrics of campaign/include/bondc/campaign/run_metrics.h, reason) and
writes what the columns allow:
  DIR/histograms.png  the distribution of every metric over the runs that
                      finished;
  DIR/safety_map.png  for each dimension swept over points (columns NAME_x,
                      NAME_y, NAME_z): the points seen from above (x, y) and
                      from the side (x, z; a view whose second coordinate
                      does not vary is left out), coloured by the largest
                      contact force of the runs at each point (or L_c when
                      nothing was touched), failed runs as crosses; one map
                      per combination of the dimensions with 2 to 4 values
                      (controller variants, body regions), on one colour
                      scale. Directions (NAME ending in normal or
                      direction) are not points.
Exits with status 3 when matplotlib cannot be imported.
"""

import csv
import math
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as error:
    print(f"plot_campaign.py: {error}; install python3-matplotlib", file=sys.stderr)
    sys.exit(3)

METRICS = ["max_contact_force", "quasi_static_force", "max_l_c", "min_controller_balance",
           "min_plant_balance", "contact_time", "saturated_fraction"]
UNITS = {"max_contact_force": "N", "quasi_static_force": "N", "max_l_c": "J",
         "min_controller_balance": "J", "min_plant_balance": "J", "contact_time": "s"}


def number(text):
    try:
        return float(text)
    except ValueError:
        return math.nan


def main(directory):
    with open(os.path.join(directory, "results.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return
    finished = [r for r in rows if r["status"] == "ok"]

    shown = [m for m in METRICS if any(math.isfinite(number(r[m])) for r in finished)]
    if shown:
        cols = min(3, len(shown))
        lines = (len(shown) + cols - 1) // cols
        fig, axes = plt.subplots(lines, cols, figsize=(4.2 * cols, 3.2 * lines), squeeze=False)
        for ax, m in zip(axes.flat, shown):
            values = [number(r[m]) for r in finished if math.isfinite(number(r[m]))]
            ax.hist(values, bins=min(40, max(5, len(values) // 4)), color="tab:blue")
            ax.set_xlabel(f"{m} ({UNITS[m]})" if m in UNITS else m)
            ax.set_ylabel("runs")
        for ax in list(axes.flat)[len(shown):]:
            ax.axis("off")
        fig.suptitle(f"{len(finished)} of {len(rows)} runs finished")
        fig.tight_layout()
        fig.savefig(os.path.join(directory, "histograms.png"), dpi=120)
        plt.close(fig)

    # Directions (a contact's normal) are swept like points but are none.
    points = [c[:-2] for c in rows[0] if c.endswith("_x") and c[:-2] + "_y" in rows[0] and c[:-2] + "_z" in rows[0]
              and not c[:-2].endswith(("normal", "direction"))]
    if not points:
        return
    touched = any(number(r["max_contact_force"]) > 0 for r in finished)
    metric = "max_contact_force" if touched else "max_l_c"
    # One map per combination of the few-valued dimensions (controller
    # variants, body regions): the worst over them would hide the better one.
    columns = list(rows[0])
    dims = columns[columns.index("status") + 1:columns.index("t_end")]
    in_point = {f"{p}_{a}" for p in points for a in "xyz"}
    groups = [c for c in dims if c not in in_point and 1 < len({r[c] for r in rows}) <= 4]
    keys = sorted({tuple(r[c] for c in groups) for r in rows})
    # A view whose second axis does not vary (points in a plane) is left out.
    views = [(a, b) for a, b in ((0, 1), (0, 2))
             if any(len({number(r[f"{p}_{'xyz'[b]}"]) for r in rows}) > 1 for p in points)] or [(0, 1)]
    panels = [(p, k) for p in points for k in keys]
    # Two maps to a row when there is one view, else a map's views side by side.
    cells = [(panel, view) for panel in panels for view in views]
    per_row = len(views) if len(views) > 1 else min(2, len(cells))
    # One colour scale for every map, so that they compare.
    values = [number(r[metric]) for r in finished if math.isfinite(number(r[metric]))]
    scale = {"vmin": min(values, default=0.0), "vmax": max(values, default=1.0)}
    lines = (len(cells) + per_row - 1) // per_row
    fig, axes = plt.subplots(lines, per_row, figsize=(6.0 * per_row, 4.6 * lines), squeeze=False)
    for ax in list(axes.flat)[len(cells):]:
        ax.axis("off")
    for ax, ((name, key), (a, b)) in zip(axes.flat, cells):
        here = [r for r in rows if tuple(r[c] for c in groups) == key]
        title = "\n".join(f"{c} = {v}" for c, v in zip(groups, key))
        # The worst run at each point: a map of the largest value there.
        worst = {}
        for r in here:
            v = number(r[metric])
            if r["status"] == "ok" and math.isfinite(v):
                p = tuple(number(r[f"{name}_{axis}"]) for axis in "xyz")
                worst[p] = max(v, worst.get(p, -math.inf))
        scatter = ax.scatter([p[a] for p in worst], [p[b] for p in worst], c=list(worst.values()),
                             cmap="viridis", s=28, **scale)
        failed = [r for r in here if r["status"] != "ok"]
        if failed:
            ax.scatter([number(r[f"{name}_{'xyz'[a]}"]) for r in failed],
                       [number(r[f"{name}_{'xyz'[b]}"]) for r in failed], marker="x", color="tab:red",
                       label="failed")
            ax.legend()
        ax.set_xlabel(f"{name} {'xyz'[a]} (m)")
        ax.set_ylabel(f"{name} {'xyz'[b]} (m)")
        ax.set_aspect("equal", adjustable="datalim")
        if title:
            ax.set_title(title, fontsize=9)
        fig.colorbar(scatter, ax=ax, label=f"{metric} ({UNITS[metric]})")
    fig.suptitle(f"safety map: largest {metric} at each point")
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "safety_map.png"), dpi=120)
    plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print("usage: plot_campaign.py DIR", file=sys.stderr)
        sys.exit(2)
    main(sys.argv[1])

#!/usr/bin/env python3
"""Plots of `bondc analyze --trajectory` (python3 and matplotlib only).

Usage: plot_dexterity.py DIR

Reads DIR/frame.csv (and DIR/tasks.csv when present) and writes
  DIR/ellipsoids_<n>.png  the rotational (Lambda_eps^-1) and translational
                          (Lambda_p^-1) dexterity ellipsoids at the start,
                          middle and end of the trajectory, drawn in 3-D at
                          the frame's position with its axes (x red, y green,
                          z blue) and the path of its origin;
  DIR/mobility.png        the eigenvalues of both blocks (and m_u) over time;
  DIR/ctm_cti.png         constrained task masses and inertias over time with
                          their thresholds a m_rob and b I_min (eqs. 3.22, 3.29).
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
    import numpy as np
except ImportError as error:
    print(f"plot_dexterity.py: {error}; install python3-matplotlib", file=sys.stderr)
    sys.exit(3)


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(text):
    return math.inf if text == "inf" else float(text)


def ellipsoid_surface(center, values, vectors, scale):
    """Points of the ellipsoid with semi-axes scale*values along vectors."""
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 40), np.linspace(0, np.pi, 20))
    unit = np.stack([np.cos(u) * np.sin(v), np.sin(u) * np.sin(v), np.cos(v)])
    axes = vectors * (scale * np.asarray(values))  # columns scaled
    points = np.tensordot(axes, unit, axes=1)
    return [points[i] + center[i] for i in range(3)]


def block(row, name):
    values = [number(row[f"{name}_lambda{k}"]) for k in (1, 2, 3)]
    vectors = np.array([[number(row[f"{name}_u{k}{a}"]) for k in (1, 2, 3)] for a in "xyz"])
    return values, vectors


def draw_frame(ax, center, R, length):
    for column, colour in zip(range(3), ("tab:red", "tab:green", "tab:blue")):
        d = R[:, column] * length
        ax.quiver(*center, *d, color=colour, linewidth=2)


def plot_ellipsoids(directory, rows):
    path = np.array([[number(r[f"p{a}"]) for a in "xyz"] for r in rows])
    extent = max(float(np.ptp(path, axis=0).max()), 0.2)
    picks = sorted({0, len(rows) // 2, len(rows) - 1})
    largest = {name: max(max(block(r, name)[0]) for r in rows) for name in ("eps", "p")}
    for n, index in enumerate(picks):
        row = rows[index]
        center = path[index]
        R = np.array([[number(row[f"R{i}{j}"]) for j in range(3)] for i in range(3)])
        fig = plt.figure(figsize=(11, 5.2))
        titles = {"eps": ("rotational, Lambda_eps^-1 (eq. 2.22)", "1/(kg m^2)"),
                  "p": ("translational, Lambda_p^-1 (eqs. 2.24-2.25)", "1/kg")}
        for k, name in enumerate(("eps", "p")):
            ax = fig.add_subplot(1, 2, k + 1, projection="3d")
            values, vectors = block(row, name)
            scale = 0.3 * extent / largest[name] if largest[name] > 0 else 0.0
            x, y, z = ellipsoid_surface(center, values, vectors, scale)
            ax.plot_surface(x, y, z, color="tab:orange" if name == "eps" else "tab:cyan", alpha=0.45,
                            linewidth=0)
            ax.plot(path[:, 0], path[:, 1], path[:, 2], color="0.4", linewidth=1)
            draw_frame(ax, center, R, 0.15 * extent)
            half = 0.6 * extent
            middle = 0.5 * (path.min(axis=0) + path.max(axis=0))
            for setter, c in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), middle):
                setter(c - half, c + half)
            ax.set_box_aspect((1, 1, 1))
            ax.set_xlabel("x [m]")
            ax.set_ylabel("y [m]")
            ax.set_zlabel("z [m]")
            title, unit = titles[name]
            ax.set_title(f"{title}\nsemi-axis = eigenvalue x {scale:.3g} m per {unit}", fontsize=9)
        fig.suptitle(f"dexterity ellipsoids at t = {number(row['time']):.3g} s "
                     f"(rank {row['rank']} of {row['full_rank']})")
        fig.savefig(os.path.join(directory, f"ellipsoids_{n}.png"), dpi=90)
        plt.close(fig)


def plot_mobility(directory, rows):
    t = [number(r["time"]) for r in rows]
    has_mu = "m_u" in rows[0]
    fig, axes = plt.subplots(1, 3 if has_mu else 2, figsize=(13 if has_mu else 9, 3.8))
    for ax, (name, label) in zip(axes, (("eps", "Lambda_eps^-1 eigenvalues [1/(kg m^2)]"),
                                        ("p", "Lambda_p^-1 eigenvalues [1/kg]"))):
        for k in (1, 2, 3):
            ax.plot(t, [number(r[f"{name}_lambda{k}"]) for r in rows], label=f"lambda_{k}")
        ax.set_xlabel("t [s]")
        ax.set_title(label, fontsize=9)
        ax.legend(fontsize=8)
    if has_mu:
        m = [number(r["m_u"]) for r in rows]
        axes[2].plot(t, [v if math.isfinite(v) else float("nan") for v in m])
        axes[2].set_xlabel("t [s]")
        axes[2].set_title("reflected mass m_u (eq. 2.27) [kg]", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "mobility.png"), dpi=90)
    plt.close(fig)


def plot_tasks(directory, rows):
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.2))
    for ax, kind, unit in ((axes[0], "ctm", "kg"), (axes[1], "cti", "kg m^2")):
        series = {}
        for r in rows:
            if r["kind"] == kind:
                series.setdefault((r["task"], r["k"]), []).append(r)
        finite = [number(r["value"]) for rs in series.values() for r in rs]
        top = 3 * max([x for x in finite if math.isfinite(x)] or [1.0])
        for (task, k), rs in sorted(series.items()):
            t = [number(r["time"]) for r in rs]
            v = [number(r["value"]) for r in rs]
            line, = ax.semilogy(t, [x if math.isfinite(x) else float("nan") for x in v],
                                label=f"{task} u{k}")
            unbounded = [ti for ti, x in zip(t, v) if not math.isfinite(x)]
            if unbounded:
                ax.plot(unbounded, [top] * len(unbounded), "x", color=line.get_color())
            if k == "1":
                ax.semilogy(t, [number(r["threshold"]) for r in rs], "--", color=line.get_color(),
                            linewidth=1, label=f"{task} threshold")
        ax.set_xlabel("t [s]")
        name = "constrained task masses (eq. 3.21)" if kind == "ctm" else "constrained task inertias (eq. 3.28)"
        ax.set_title(f"{name} [{unit}]; x: unbounded", fontsize=9)
        if series:
            ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "ctm_cti.png"), dpi=90)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    directory = sys.argv[1]
    rows = read_rows(os.path.join(directory, "frame.csv"))
    if not rows:
        print("plot_dexterity.py: frame.csv has no samples", file=sys.stderr)
        return 1
    plot_ellipsoids(directory, rows)
    plot_mobility(directory, rows)
    tasks = os.path.join(directory, "tasks.csv")
    if os.path.exists(tasks):
        plot_tasks(directory, read_rows(tasks))
    return 0


if __name__ == "__main__":
    sys.exit(main())

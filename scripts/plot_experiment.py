#!/usr/bin/env python3
"""Plots of `bondc experiment NAME` (python3 and matplotlib only).

Usage: plot_experiment.py DIR

Reads DIR/manifest.csv (experiment, name, label, file per controller run)
and each run's CSV (the closed-loop engine's columns, docs/scenarios.md),
and writes what the columns allow:
  DIR/task_errors.png   Cartesian errors of every task over time (sec. 3.5);
  DIR/rmse.png          RMSE (eq. 3.53) per controller and task, bars;
  DIR/power.png         supplied power -tau^T q' against the storage rate S'
                        (figs. 3.13, 3.18), one panel per controller;
  DIR/energies.png      kinetic energy, controller storage, L_c with L_max,
                        environment (device) energy (fig. 4.11);
  DIR/contact_force.png contact (device) force, the stop instant and, for
                        ch4-collision, the quasi-static instant (fig. 4.13),
                        external torque estimate against the 20 N m threshold;
  DIR/ctm_cti.png       CTM, CTI and scaling factors (figs. 3.11, 3.15) when
                        a controller's telemetry has tm_ctm_*, tm_cti_*,
                        tm_gamma_*, tm_mu_*, tm_kappa or tm_rho columns.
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
    print(f"plot_experiment.py: {error}; install python3-matplotlib", file=sys.stderr)
    sys.exit(3)

L_MAX = 0.52  # J, sec. 4.3.4
STOP_THRESHOLD = 20.0  # N m, sec. 4.2.1

# Each task's error column, the first of the candidates a run logged: the
# hand-written stand-in, the superposition controllers (the flange spring's
# rotation) and the nullspace-projection ones (a spring of its own).
TASKS = [
    (("tm_e_flange",), "main task (flange) error", "m"),
    (("tm_e_elbow",), "elbow error", "m"),
    (("tm_e_rotation", "tm_e_flange_rotation", "tm_e_orientation_rotation"), "orientation error", "rad"),
]


def task_column(run, columns):
    """The first of `columns` that `run` has, None for none."""
    return next((c for c in columns if c in run), None)


def number(text):
    if text == "inf":
        return math.inf
    if text == "-inf":
        return -math.inf
    return float(text)


def read_run(path):
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        columns = {name: [] for name in header}
        for row in reader:
            for name, value in zip(header, row):
                columns[name].append(number(value))
    return columns


def has_signal(run, column):
    return column in run and any(v != 0.0 for v in run[column])


def save(fig, directory, name):
    fig.tight_layout()
    fig.savefig(os.path.join(directory, name), dpi=110)
    plt.close(fig)


def logged_tasks(runs):
    return [t for t in TASKS if any(has_signal(r, task_column(r, t[0])) for _, r in runs)]


def task_errors(directory, runs):
    tasks = logged_tasks(runs)
    if not tasks:
        return
    fig, axes = plt.subplots(len(tasks), 1, figsize=(9, 2.8 * len(tasks)), squeeze=False)
    for ax, (columns, title, unit) in zip(axes[:, 0], tasks):
        scale, shown = (1e3, "mm") if unit == "m" else (1.0, unit)
        for label, run in runs:
            column = task_column(run, columns)
            if column:
                ax.plot(run["t"], [scale * v for v in run[column]], label=label)
        ax.set_xlabel("time (s)")
        ax.set_ylabel(f"{title} ({shown})")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    save(fig, directory, "task_errors.png")


def rmse_bars(directory, runs):
    tasks = logged_tasks(runs)
    if not tasks:
        return
    fig, axes = plt.subplots(1, len(tasks), figsize=(4.2 * len(tasks), 3.6), squeeze=False)
    for ax, (columns, title, unit) in zip(axes[0], tasks):
        scale, shown = (1e3, "mm") if unit == "m" else (1.0, unit)
        labels, values = [], []
        for label, run in runs:
            e = run.get(task_column(run, columns), [])
            labels.append(label)
            values.append(scale * math.sqrt(sum(v * v for v in e) / len(e)) if e else 0.0)
        ax.bar(range(len(values)), values, color=[f"C{i}" for i in range(len(values))])
        ax.set_xticks(range(len(values)))
        ax.set_xticklabels([l.replace(" (", "\n(") for l in labels], fontsize=7)
        ax.set_ylabel(f"RMSE {title} ({shown})")
        ax.set_title("eq. (3.53)", fontsize=9)
    save(fig, directory, "rmse.png")


def power(directory, runs):
    runs = [(l, r) for l, r in runs if "tm_supplied_power" in r and "tm_storage_rate" in r]
    if not runs:
        return
    fig, axes = plt.subplots(len(runs), 1, figsize=(9, 3 * len(runs)), squeeze=False)
    for ax, (label, run) in zip(axes[:, 0], runs):
        ax.plot(run["t"], run["tm_supplied_power"], label="supplied power $-\\tau^T \\dot q$")
        ax.plot(run["t"], run["tm_storage_rate"], label="storage rate $\\dot S$", alpha=0.8)
        ax.set_xlabel("time (s)")
        ax.set_ylabel("power (W)")
        ax.set_title(label, fontsize=9)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    save(fig, directory, "power.png")


def energies(directory, runs, experiment):
    fig, axes = plt.subplots(len(runs), 1, figsize=(9, 3.2 * len(runs)), squeeze=False)
    for ax, (label, run) in zip(axes[:, 0], runs):
        for column, name in [
            ("kinetic", "kinetic energy T"),
            ("tm_storage", "controller storage U"),
            ("tm_l_c", "L_c = T + U (eq. 4.8)"),
            ("environment_energy", "environment energy"),
            ("controller_balance", "controller balance"),
            ("plant_balance", "plant balance (dissipated)"),
        ]:
            if has_signal(run, column):
                ax.plot(run["t"], run[column], label=name)
        if experiment == "ch4-collision":
            ax.axhline(L_MAX, color="k", linestyle="--", linewidth=1, label="L_max = 0.52 J")
            stop = first_time(run, "stopped", lambda v: v > 0.0)
            if stop is not None:
                ax.axvline(stop, color="r", linestyle=":", label="stop")
                ax.set_ylim(-0.1, max(2.0, 3 * L_MAX))
        ax.set_xlabel("time (s)")
        ax.set_ylabel("energy (J)")
        ax.set_title(label, fontsize=9)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    save(fig, directory, "energies.png")


def first_time(run, column, predicate):
    for t, v in zip(run["t"], run.get(column, [])):
        if predicate(v):
            return t
    return None


def contact_force(directory, runs, experiment):
    # contact_force sums every contact element; with a collision stop the
    # run also logs the observer's tau_ext_max.
    runs = [(l, r, "contact_force") for l, r in runs if has_signal(r, "contact_force")]
    if not runs:
        return
    observer = any("tau_ext_max" in r for _, r, _ in runs)
    fig, axes = plt.subplots(2 if observer else 1, 1, figsize=(9, 6.4 if observer else 3.4), sharex=True,
                             squeeze=False)
    axes = axes[:, 0]
    for i, (label, run, column) in enumerate(runs):
        color = f"C{i}"
        axes[0].plot(run["t"], run[column], color=color, label=label)
        contact = first_time(run, column, lambda v: v > 0.0)
        if contact is not None and experiment == "ch4-collision":
            axes[0].axvline(contact + 0.5, color=color, linestyle=":",
                            label="first contact + 0.5 s (quasi-static)")
        stop = first_time(run, "stopped", lambda v: v > 0.0)
        if stop is not None:
            axes[0].axvline(stop, color="r", linestyle="--", label="stop (brakes)")
        if observer and "tau_ext_max" in run:
            axes[1].plot(run["t"], run["tau_ext_max"], color=color, label=label)
    axes[0].set_ylabel("contact force (N)")
    if observer:
        axes[1].axhline(STOP_THRESHOLD, color="k", linestyle="--", linewidth=1,
                        label="threshold 20 N m")
        axes[1].set_ylabel("max_i |tau_ext,i| estimate (N m)")
    axes[-1].set_xlabel("time (s)")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    save(fig, directory, "contact_force.png")


def ctm_cti(directory, runs):
    prefixes = [("tm_ctm_", "CTM (kg)"), ("tm_cti_", "CTI (kg m$^2$)"),
                ("tm_gamma_", "scaling $\\gamma$ (-)"), ("tm_mu_", "scaling $\\mu$ (-)"),
                ("tm_kappa", "$\\kappa$ (-)"), ("tm_rho", "$\\rho$ (-)")]
    panels = []
    for prefix, ylabel in prefixes:
        series = [(l, c, r) for l, r in runs for c in r if c.startswith(prefix)]
        if series:
            panels.append((ylabel, series))
    if not panels:
        return
    fig, axes = plt.subplots(len(panels), 1, figsize=(9, 2.8 * len(panels)), squeeze=False)
    for ax, (ylabel, series) in zip(axes[:, 0], panels):
        for label, column, run in series:
            ax.plot(run["t"], run[column], label=f"{label.split(' (')[0]}: {column[3:]}")
        ax.set_xlabel("time (s)")
        ax.set_ylabel(ylabel)
        if ylabel.startswith(("CTM", "CTI")):
            # Masses and inertias span decades near a conflict (fig. 3.11);
            # an unbounded direction (inf) is left out of the plot.
            ax.set_yscale("log")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    save(fig, directory, "ctm_cti.png")


def main():
    if len(sys.argv) != 2:
        print("usage: plot_experiment.py DIR", file=sys.stderr)
        return 2
    directory = sys.argv[1]
    with open(os.path.join(directory, "manifest.csv"), newline="") as f:
        manifest = list(csv.DictReader(f))
    if not manifest:
        return 0
    experiment = manifest[0]["experiment"]
    runs = [(m["label"], read_run(os.path.join(directory, m["file"]))) for m in manifest]
    task_errors(directory, runs)
    rmse_bars(directory, runs)
    power(directory, runs)
    energies(directory, runs, experiment)
    contact_force(directory, runs, experiment)
    ctm_cti(directory, runs)
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""A tuning run's plots (what `autoscan tune` runs on its folder before it is committed).

Reads DIR/evaluations.csv and DIR/courses.csv (docs/tuning.md); writes DIR/convergence.png and
.svg (each evaluation's objective and the best so far) and DIR/courses.png and .svg (each
course's RMS and largest cross-track error, defaults beside tuned). matplotlib: Debian's
python3-matplotlib.
"""

import csv
import os
import sys

import plotting

plt = plotting.pyplot("tune's plots")


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def save(fig, folder, stem):
    fig.tight_layout()
    plotting.save(plt, fig, folder, stem)


def convergence(folder):
    evaluations = rows(os.path.join(folder, "evaluations.csv"))
    x = [int(r["evaluation"]) for r in evaluations]  # 0: the defaults
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(x, [float(r["objective"]) for r in evaluations], "o", ms=3, alpha=0.5,
            label="each evaluation")
    ax.step(x, [float(r["best_objective"]) for r in evaluations], where="post", lw=2,
            label="best so far")
    ax.set_xlabel("evaluation (0: the defaults)")
    ax.set_ylabel("objective (training courses' summed cost)")
    ax.set_yscale("log")
    ax.set_title("convergence", fontsize=10)
    ax.grid(True, alpha=0.3, which="both")
    ax.legend(fontsize=8)
    save(fig, folder, "convergence")


def courses(folder):
    table = rows(os.path.join(folder, "courses.csv"))
    names = []
    for r in table:
        label = ("" if r["set"] == "training" else "held-out: ") + r["course"]
        if label not in names:
            names.append(label)
    fig, axes = plt.subplots(1, 2, figsize=(10, 0.45 * len(names) + 1.5), sharey=True)
    for ax, column, title in zip(axes, ("cross_track_rms_m", "cross_track_max_m"),
                                 ("RMS cross-track [m]", "largest cross-track [m]")):
        for k, params in enumerate(("default", "tuned")):
            values = {}
            for r in table:
                if r["params"] == params:
                    label = ("" if r["set"] == "training" else "held-out: ") + r["course"]
                    values[label] = float(r[column])
            y = [i + (0.2 if k else -0.2) for i in range(len(names))]
            ax.barh(y, [values.get(n, 0.0) for n in names], height=0.4, label=params)
        ax.set_yticks(range(len(names)))
        ax.set_yticklabels(names, fontsize=8)
        ax.set_xlabel(title)
        ax.grid(True, axis="x", alpha=0.3)
    axes[0].invert_yaxis()  # the first course on top (the axes share y: once for both)
    axes[0].legend(fontsize=8)
    save(fig, folder, "courses")


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: tune_report.py DIR")
    convergence(sys.argv[1])
    courses(sys.argv[1])


if __name__ == "__main__":
    main()

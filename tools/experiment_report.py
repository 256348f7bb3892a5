#!/usr/bin/env python3
"""An experiment's report: tables, plots and one page (what `autoscan experiment report` runs).

Reads DIR/index.csv and each trial folder's metrics.json and progress.csv (docs/trial.md);
writes OUT (DIR/report by default): trials.csv, summary.csv, plots/*.png and *.svg, index.html
and report.md. Plots are drawn with matplotlib (Debian: python3-matplotlib). A group is the
trials that differ only in their seed; curves are the group's mean with the seeds' range as a
band. docs/experiments.md#the-report describes every file.
"""

import argparse
import csv
import html
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile

import plotting

plt = plotting.pyplot("experiment report")

GROUP_KEYS = ["world", "planner", "tracker", "sensor", "budget_kind", "budget", "path",
              "settings"]
# (column, metrics.json path, scale): one number per trial for trials.csv and summary.csv.
METRICS = [
    ("coverage_percent", ("coverage", "fraction"), 100.0),
    ("iou", ("coverage", "iou"), 1.0),
    ("time_to_90_s", ("coverage", "time_to_90_s"), 1.0),
    ("distance_to_90_m", ("coverage", "distance_to_90_m"), 1.0),
    ("distance_m", ("distance_m",), 1.0),
    ("sim_time_s", ("sim_time_s",), 1.0),
    ("rmse_mm", ("accuracy", "rmse_m"), 1000.0),
    ("hausdorff_m", ("accuracy", "hausdorff_m"), 1.0),
    ("integrated_curvature_rad", ("integrated_curvature_rad",), 1.0),
    ("collisions", ("collisions", "count"), 1.0),
    ("energy_wh", ("energy", "total_wh"), 1.0),
    ("planner_median_ms", ("compute", "planner_ms", "total", "median"), 1.0),
    ("real_time_factor", ("compute", "real_time_factor"), 1.0),
]
# A tracking run's (kind track): summary.json's figures.
TRACK_METRICS = [
    ("cross_track_rms_m", ("cross_track_rms_m",), 1.0),
    ("cross_track_max_m", ("cross_track_max_m",), 1.0),
    ("heading_error_rms_rad", ("heading_error_rms_rad",), 1.0),
    ("time_s", ("time_to_finish_s",), 1.0),
    ("distance_m", ("distance_m",), 1.0),
    ("energy_wh", ("energy_j",), 1.0 / 3600.0),
    ("mean_slip_m_s", ("mean_slip_m_s",), 1.0),
]
SUMMARY = ["coverage_percent", "time_to_90_s", "distance_to_90_m", "distance_m", "rmse_mm",
           "hausdorff_m", "integrated_curvature_rad", "collisions"]
# (name, x column, y column, y scale, x label, y label) of the curves drawn per world.
CURVES = [
    ("coverage_time", "t", "coverage", 100.0, "time [s]", "coverage [%]"),
    ("coverage_distance", "distance_m", "coverage", 100.0, "distance driven [m]", "coverage [%]"),
    ("rmse_time", "t", "rmse_m", 1000.0, "time [s]", "map RMSE [mm]"),
    ("hausdorff_time", "t", "hausdorff_m", 1.0, "time [s]", "map Hausdorff distance [m]"),
    ("curvature_distance", "distance_m", "integrated_curvature_rad", 1.0, "distance driven [m]",
     "integrated curvature [rad]"),
]


def write_atomically(path, text, mode="w"):
    folder = os.path.dirname(path) or "."
    fd, temporary = tempfile.mkstemp(dir=folder, prefix=".partial-")
    with os.fdopen(fd, mode) as f:
        f.write(text)
    os.replace(temporary, path)


def table_csv(header, rows):
    lines = [",".join(header)]
    for row in rows:
        cells = []
        for value in row:
            text = "" if value is None else str(value)
            if any(c in text for c in ',"\n'):
                text = '"' + text.replace('"', '""') + '"'
            cells.append(text)
        lines.append(",".join(cells))
    return "\n".join(lines) + "\n"


def lookup(metrics, path, scale):
    value = metrics
    for key in path:
        if not isinstance(value, dict) or key not in value:
            return None
        value = value[key]
    return None if value is None else float(value) * scale


def number(value, digits=2):
    return "" if value is None else f"{value:.{digits}f}"


def read_progress(path):
    if not os.path.isfile(path):
        return []
    with open(path, newline="") as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


def read_course(path):
    """A path CSV's (x, y) points ('#' lines skipped, a header first); [] when unreadable."""
    try:
        with open(path, newline="") as f:
            lines = [line for line in f if line.strip() and not line.startswith("#")]
        return [(float(r["x"]), float(r["y"])) for r in csv.DictReader(lines)]
    except (OSError, KeyError, ValueError):
        return []


def load_trials(folder):
    index = os.path.join(folder, "index.csv")
    if not os.path.isfile(index):
        sys.exit(f"autoscan: error: {index}: not found; is {folder} an experiment's output "
                 "folder (autoscan experiment run ... --out DIR)?")
    with open(index, newline="") as f:
        rows = list(csv.DictReader(f))
    trials = []
    for row in rows:
        trial = dict(row)
        for key in GROUP_KEYS + ["seed"]:  # an index from before a column existed
            trial.setdefault(key, "")
        trial["metrics"] = None
        for name in ("metrics.json", "summary.json"):  # a trial's, a tracking run's
            path = os.path.join(folder, row["folder"], name)
            if os.path.isfile(path):
                trial["metrics"] = json.load(open(path))
                break
        trial["tracking"] = read_progress(os.path.join(folder, row["folder"], "tracking.csv"))
        trial["progress"] = read_progress(os.path.join(folder, row["folder"], "progress.csv"))
        base = row["planner"] or row["tracker"]
        trial["method"] = base + (f" [{row['settings']}]" if row["settings"] else "")
        trial["group"] = tuple(row.get(k, "") for k in GROUP_KEYS)
        trials.append(trial)
    return trials


def spread(values):
    values = [v for v in values if v is not None]
    if not values:
        return None, None, None, None
    sd = statistics.stdev(values) if len(values) > 1 else 0.0
    return statistics.mean(values), sd, min(values), max(values)


def groups_of(trials):
    groups = {}
    for t in trials:
        groups.setdefault(t["group"], []).append(t)
    return groups


def sampled(progress, x, y, scale, grid):
    """y at each grid x, linear between rows; after the last row its value (the trial ended)."""
    xs = [row[x] for row in progress]
    ys = [row[y] * scale for row in progress]
    out, j = [], 0
    for g in grid:
        while j + 1 < len(xs) and xs[j + 1] < g:
            j += 1
        if j + 1 >= len(xs) or g <= xs[j]:
            out.append(ys[j] if g >= xs[j] else ys[0])
        else:
            s = (g - xs[j]) / (xs[j + 1] - xs[j]) if xs[j + 1] > xs[j] else 1.0
            out.append(ys[j] + s * (ys[j + 1] - ys[j]))
    return out


def short_labels(methods):
    """Each method's label without the settings that every one of them shares (said once in the
    title instead): what tells the curves apart."""
    parsed = []
    for m in methods:
        base, _, rest = m.partition(" [")
        parsed.append((base, rest.rstrip("]").split(";") if rest else []))
    common = set.intersection(*(set(s) for _, s in parsed)) if parsed else set()
    labels = []
    for base, settings in parsed:
        kept = [x for x in settings if x not in common]
        labels.append(base + (f" [{';'.join(kept)}]" if kept else ""))
    return labels, ";".join(x for x in parsed[0][1] if x in common) if parsed else ""


def style(k, count):
    """Colour and dash of curve k of count: ten colours, then the same with dashes; tab20 beyond
    twenty."""
    if count <= 10:
        return {"color": f"C{k}"}
    if count <= 20:
        return {"color": f"C{k % 10}", "linestyle": "-" if k < 10 else "--"}
    return {"color": plt.get_cmap("tab20")(k % 20), "linestyle": ["-", "--", ":"][k // 20 % 3]}


def new_figure(labels):
    """A figure with room for its legend: inside for a few short labels, else to the right."""
    longest = max((len(x) for x in labels), default=0)
    outside = len(labels) > 6 or longest > 45
    width = 7.0 + (min(longest, 90) * 0.065 if outside else 0.0)
    fig, ax = plt.subplots(figsize=(width, 4.2 if len(labels) <= 14 else 5.2))
    return fig, ax, outside


def finish(fig, ax, xlabel, ylabel, title, legend_size, plots, stem, outside=False):
    """Labels, grid and legend, then the figure as PNG and SVG, each written beside and moved
    into place."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    ax.grid(True, alpha=0.3)
    if outside:
        ax.legend(fontsize=legend_size, loc="upper left", bbox_to_anchor=(1.01, 1.0),
                  borderaxespad=0.0)
    else:
        ax.legend(fontsize=legend_size)
    fig.tight_layout()
    plotting.save(plt, fig, plots, stem)


def draw_curves(trials, plots, world):
    figures = []
    groups = groups_of([t for t in trials if t["world"] == world and t["progress"]])
    if not groups:
        return figures
    labels, common = short_labels([members[0]["method"] for members in groups.values()])
    for name, x, y, scale, xlabel, ylabel in CURVES:
        fig, ax, outside = new_figure(labels)
        for k, members in enumerate(groups.values()):
            # From where every seed has a row (the first, 10 s in) to the last seed's end.
            begin = max(t["progress"][0][x] for t in members)
            end = max(t["progress"][-1][x] for t in members)
            grid = [begin + (end - begin) * i / 200 for i in range(201)]
            curves = [sampled(t["progress"], x, y, scale, grid) for t in members]
            mean = [statistics.mean(c[i] for c in curves) for i in range(len(grid))]
            line, = ax.plot(grid, mean, label=f"{labels[k]} ({len(members)} seeds)",
                            **style(k, len(groups)))
            if len(curves) > 1:
                low = [min(c[i] for c in curves) for i in range(len(grid))]
                high = [max(c[i] for c in curves) for i in range(len(grid))]
                ax.fill_between(grid, low, high, color=line.get_color(), alpha=0.2, linewidth=0)
        stem = f"{world}-{name}"
        title = f"{world}: {ylabel.split(' [')[0]} over {xlabel.split(' [')[0]}"
        finish(fig, ax, xlabel, ylabel, title + (f"\nall with {common}" if common else ""), 8,
               plots, stem, outside)
        figures.append((stem, f"{world}: {ylabel} over {xlabel}"))
    return figures


def draw_tracking(trials, plots):
    """Per world and path: each setting's cross-track error over the distance driven, and its
    forward speed over time."""
    figures = []
    for world, path in sorted({(t["world"], t["path"]) for t in trials if t["tracking"]}):
        runs = [t for t in trials if t["world"] == world and t["path"] == path and t["tracking"]]
        labels, common = short_labels([t["method"] for t in runs])
        fig, ax, outside = new_figure(labels)
        for k, t in enumerate(runs):
            rows, along, distance = t["tracking"], [], 0.0
            for i, row in enumerate(rows):
                if i:
                    distance += math.hypot(row["x"] - rows[i - 1]["x"], row["y"] - rows[i - 1]["y"])
                along.append(distance)
            ax.plot(along, [abs(row["cross_track"]) for row in rows], label=labels[k],
                    linewidth=1, **style(k, len(runs)))
        stem = f"{world}-{path}-cross_track"
        title = f"{world}, {path}: cross-track error along the path"
        finish(fig, ax, "distance driven [m]", "|cross-track error| [m]",
               title + (f"\nall with {common}" if common else ""), 7, plots, stem, outside)
        figures.append((stem, f"{world}, {path}: cross-track error over distance"))
        fig, ax, outside = new_figure(labels)
        for k, t in enumerate(runs):
            times = [row["t"] for row in t["tracking"]]
            ax.plot(times, [row["v"] for row in t["tracking"]], label=labels[k], linewidth=1,
                    **style(k, len(runs)))
        stem = f"{world}-{path}-speed"
        title = f"{world}, {path}: forward speed over time"
        finish(fig, ax, "time [s]", "forward speed [m/s]",
               title + (f"\nall with {common}" if common else ""), 7, plots, stem, outside)
        figures.append((stem, f"{world}, {path}: forward speed over time"))
        fig, ax, outside = new_figure(labels + ["the course"])
        course = read_course((runs[0]["metrics"] or {}).get("path", ""))
        if course:
            ax.plot([p[0] for p in course], [p[1] for p in course], color="black", linewidth=4,
                    alpha=0.25, label="the course")
        for k, t in enumerate(runs):
            ax.plot([row["x"] for row in t["tracking"]], [row["y"] for row in t["tracking"]],
                    label=labels[k], linewidth=1, **style(k, len(runs)))
        ax.set_aspect("equal", adjustable="datalim")
        stem = f"{world}-{path}-driven"
        title = f"{world}, {path}: the driven path over the course, from above"
        finish(fig, ax, "x [m]", "y [m]", title + (f"\nall with {common}" if common else ""), 7,
               plots, stem, outside)
        figures.append((stem, f"{world}, {path}: the driven path over the course (top view)"))
    return figures


def render_top_views(trials, folder, plots, autoscan):
    """Per tracking run: the world, the course and the driven trail from above, drawn by
    `autoscan render --camera course` (EGL, off-screen). Returns the figures and a note: empty,
    or why the views are missing (the first refusal; the plots above do without EGL)."""
    figures = []
    for t in sorted((t for t in trials if t["tracking"] and t["metrics"]), key=lambda t: t["id"]):
        world, path = t["metrics"].get("world", ""), t["metrics"].get("path", "")
        trajectory = os.path.join(folder, t["folder"], "trajectory.tum")
        stem = f"{t['id']}-top"
        command = [autoscan, "render", world, "--camera", "course", "--path", path,
                   "--trajectory", trajectory, "--width", "800", "--height", "600",
                   "--out", os.path.join(plots, stem + ".png")]
        done = subprocess.run(command, capture_output=True, text=True)
        if done.returncode != 0:
            lines = (done.stderr or done.stdout).strip().splitlines()
            return figures, f"the renderer's top views were not drawn ({t['id']}: " + \
                (lines[-1] if lines else f"exit {done.returncode}") + ")"
        figures.append((stem, f"{t['world']}, {t['path']}, {t['method']}: the driven path "
                              "(orange) over the course (cyan), drawn by the renderer"))
    return figures, ""


def stage_table(trials):
    """As the paper's Table II: a row per world and method, and per planner stage the mean over
    every cycle of those trials and the largest time. Trials written before `mean` and `cycles`
    were recorded count with their median, one cycle each."""
    rows_of, stages = {}, []
    for t in trials:
        m = t["metrics"]
        if not m:
            continue
        for stage, figures in m.get("compute", {}).get("planner_ms", {}).items():
            if stage not in stages:
                stages.append(stage)
            key = (t["world"], t["method"])
            entry = rows_of.setdefault(key, {}).setdefault(stage, [0.0, 0, []])
            cycles = figures.get("cycles", 1)
            entry[0] += figures.get("mean", figures["median"]) * cycles
            entry[1] += cycles
            entry[2].append(figures["max"])
    header = ["world", "method"] + [f"{stage} mean (max) [ms]" for stage in stages]
    rows = []
    for (world, method), per_stage in rows_of.items():
        row = [world, method]
        for stage in stages:
            total, cycles, maxima = per_stage.get(stage, [0.0, 0, []])
            row.append(f"{total / cycles:.1f} ({max(maxima):.1f})" if cycles else "")
        rows.append(row)
    return header, rows


def html_table(header, rows):
    head = "".join(f"<th>{html.escape(h)}</th>" for h in header)
    body = "".join("<tr>" + "".join(f"<td>{html.escape(str(c))}</td>" for c in row) + "</tr>"
                   for row in rows)
    return f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


def md_table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(c) if c not in ("", None) else "-" for c in row) + " |"
              for row in rows]
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder", help="the experiment's output folder")
    parser.add_argument("--out", help="the report's folder (default: FOLDER/report)")
    parser.add_argument("--autoscan", help="the autoscan program, to draw each tracking run's "
                        "top view with its renderer (none: matplotlib's plots only)")
    args = parser.parse_args()
    out = args.out or os.path.join(args.folder, "report")
    plots = os.path.join(out, "plots")
    trials = load_trials(args.folder)  # refuses a folder that is not an experiment's
    os.makedirs(plots, exist_ok=True)
    name = json.load(open(os.path.join(args.folder, "experiment.json"))).get("name", "experiment") \
        if os.path.isfile(os.path.join(args.folder, "experiment.json")) else "experiment"

    track = any(t["path"] for t in trials)
    metrics = TRACK_METRICS if track else METRICS
    summary_metrics = [c for c, _, _ in TRACK_METRICS] if track else SUMMARY
    columns = ["id"] + GROUP_KEYS + ["seed", "status"] + [c for c, _, _ in metrics]
    trial_rows = []
    for t in trials:
        values = [lookup(t["metrics"], p, s) if t["metrics"] else None for _, p, s in metrics]
        t["values"] = dict(zip([c for c, _, _ in metrics], values))
        trial_rows.append([t["id"]] + [t[k] for k in GROUP_KEYS] + [t["seed"], t["status"]] +
                          [number(v, 4) for v in values])
    write_atomically(os.path.join(out, "trials.csv"), table_csv(columns, trial_rows))

    summary_header = GROUP_KEYS + ["seeds", "ran"]
    for c in summary_metrics:
        summary_header += [f"{c}_mean", f"{c}_sd", f"{c}_min", f"{c}_max"]
    summary_rows, shown_rows = [], []
    for key, members in groups_of(trials).items():
        ran = [t for t in members if t["metrics"]]
        row, shown = list(key) + [len(members), len(ran)], [members[0]["world"],
                                                            members[0]["method"], len(ran)]
        for c in summary_metrics:
            mean, sd, low, high = spread([t["values"][c] for t in ran])
            row += [number(mean, 4), number(sd, 4), number(low, 4), number(high, 4)]
            digits = 1 if c in SUMMARY and c != "hausdorff_m" else 3
            shown.append("" if mean is None else
                         f"{mean:.{digits}f} ({low:.{digits}f}-{high:.{digits}f})")
        summary_rows.append(row)
        shown_rows.append(shown)
    write_atomically(os.path.join(out, "summary.csv"), table_csv(summary_header, summary_rows))

    figures = draw_tracking(trials, plots) if track else []
    render_note = ""
    if track and args.autoscan:
        views, render_note = render_top_views(trials, args.folder, plots, args.autoscan)
        figures += views
        if render_note:
            print(f"autoscan experiment report: {render_note}", file=sys.stderr)
    for world in sorted({t["world"] for t in trials}) if not track else []:
        figures += draw_curves(trials, plots, world)
    stage_header, stage_rows = stage_table(trials)

    shown_header = ["world", "method", "seeds" if not track else "runs"] + \
        [f"{c} mean (range)" for c in summary_metrics]
    failed = [t for t in trials if t["status"] in ("error", "pending")]
    status_line = (f"{len(trials)} trials, {len(trials) - len(failed)} with a folder"
                   + (f"; {len(failed)} failed or not run: "
                      + ", ".join(t["id"] for t in failed) if failed else ""))
    videos = [(t["id"], os.path.relpath(os.path.join(args.folder, t["folder"], "video.mp4"), out))
              for t in trials if os.path.isfile(os.path.join(args.folder, t["folder"], "video.mp4"))]

    page = [f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{html.escape(name)}</title>",
            "<style>body{font-family:sans-serif;margin:2em;max-width:75em}"
            "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;"
            "padding:0.2em 0.5em;font-size:90%}img{max-width:48%;margin:0.5%}</style></head><body>",
            f"<h1>Experiment {html.escape(name)}</h1><p>{html.escape(status_line)}</p>",
            f"<p>{html.escape(render_note)}</p>" if render_note else "",
            "<h2>Per group (mean and range over seeds)</h2>", html_table(shown_header, shown_rows),
            "<h2>Curves</h2>"]
    page += [f"<img src='plots/{stem}.png' alt='{html.escape(title)}' title='{html.escape(title)}'>"
             for stem, title in figures]
    page += ["<h2>Planner stages</h2>", html_table(stage_header, stage_rows)]
    if videos:
        page.append("<h2>Videos</h2>")
        page += [f"<p>{html.escape(i)}</p><video controls preload='metadata' width='640' "
                 f"src='{html.escape(v)}'></video>" for i, v in videos]
    page += ["<h2>Trials</h2>", html_table(columns, trial_rows), "</body></html>"]
    write_atomically(os.path.join(out, "index.html"), "\n".join(page) + "\n")

    md = [f"# Experiment {name}", "", status_line, ""] + ([render_note, ""] if render_note else []) + [
          "## Per group (mean and range over seeds)",
          "", md_table(shown_header, shown_rows), "", "## Curves", ""]
    md += [f"![{title}](plots/{stem}.png)" for stem, title in figures]
    md += ["", "## Planner stages", "", md_table(stage_header, stage_rows), ""]
    if videos:
        md += ["## Videos", ""] + [f"- [{i}]({v})" for i, v in videos] + [""]
    md += ["## Trials", "", md_table(columns, trial_rows), ""]
    write_atomically(os.path.join(out, "report.md"), "\n".join(md))
    print(f"{name}: {status_line}; {len(figures)} plots; {os.path.join(out, 'index.html')}")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""A soak's plot (what `autoscan bench soak` runs on its folder before it is committed).

Reads DIR/memory.csv and DIR/summary.json (docs/reliability.md#soak); writes DIR/memory.png and
.svg: resident memory and the map's size over simulated time, resident memory against the map's
size with the least-squares line of summary.json, and the wall time each sample's interval took
against the map's size (what the trial's cost does with the map). matplotlib: Debian's
python3-matplotlib.
"""

import csv
import json
import os
import sys

import plotting

plt = plotting.pyplot("bench soak's plot")


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: soak_report.py DIR")
    folder = sys.argv[1]
    with open(os.path.join(folder, "memory.csv"), newline="") as f:
        samples = list(csv.DictReader(f))
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    minutes = [float(s["t"]) / 60 for s in samples]
    resident = [float(s["resident_mib"]) for s in samples]
    points = [int(s["map_points"]) / 1e6 for s in samples]
    fig, (over_time, over_map, pace) = plt.subplots(1, 3, figsize=(15, 4))
    over_time.plot(minutes, resident, "o-", ms=3, color="C0", label="resident memory")
    over_time.set_xlabel("simulated time [min]")
    over_time.set_ylabel("resident memory [MiB]", color="C0")
    map_axis = over_time.twinx()
    map_axis.plot(minutes, points, "s--", ms=3, color="C1", label="map points")
    map_axis.set_ylabel("map points [millions]", color="C1")
    over_time.set_title("over time", fontsize=10)
    over_time.grid(True, alpha=0.3)
    over_map.plot(points, resident, "o", ms=3, label="samples")
    fit = summary.get("fit")
    if fit and points:
        ends = [min(points), max(points)]
        line = [fit["base_mib"] + fit["bytes_per_map_point"] * p * 1e6 / 2**20 for p in ends]
        over_map.plot(ends, line, "-", lw=1.5,
                      label=f"{fit['bytes_per_map_point']:.0f} bytes a point, R² {fit['r2']:.3f}")
    over_map.set_xlabel("map points [millions]")
    over_map.set_ylabel("resident memory [MiB]")
    over_map.set_title("against the map", fontsize=10)
    over_map.grid(True, alpha=0.3)
    over_map.legend(fontsize=8)
    wall = [float(s["wall_s"]) for s in samples]
    seconds = [float(s["t"]) for s in samples]
    per_minute = [60 * (w1 - w0) / (t1 - t0) for w0, w1, t0, t1 in
                  zip([0.0] + wall, wall, [0.0] + seconds, seconds) if t1 > t0]
    pace.plot(points[:len(per_minute)], per_minute, "o-", ms=3, color="C2")
    pace.set_xlabel("map points [millions]")
    pace.set_ylabel("wall seconds per simulated minute")
    pace.set_title("the trial's pace", fontsize=10)
    pace.set_ylim(bottom=0)
    pace.grid(True, alpha=0.3)
    fig.suptitle(f"soak: {os.path.basename(summary['world'])}, {summary['status']} after "
                 f"{summary['sim_time_s']:.0f} s", fontsize=11)
    fig.tight_layout()
    plotting.save(plt, fig, folder, "memory")


if __name__ == "__main__":
    main()

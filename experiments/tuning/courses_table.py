"""The table of experiments/tuning/courses.sh: MODE (compare, rates), OUT, the courses' CSV."""

import csv
import json
import os
import sys

mode, out, courses = sys.argv[1:4]
rows = [r for r in csv.reader(open(courses)) if r and not r[0].startswith("#")][1:]


def summary(setting, world, path):
    return json.load(open(os.path.join(out, setting, f"{world}-{path}", "summary.json")))


def cell(m):
    mark = "" if m["status"] == "arrived" else f" ({m['status']})"
    return f"{m['cross_track_rms_m']:.3f} / {m['cross_track_max_m']:.3f}{mark}"


if mode == "compare":
    columns = [f"{t}-{s}" for t in ("pure-pursuit", "stanley") for s in ("default", "tuned")]
    print("RMS / largest cross-track error [m] (and the status when the tracker did not arrive)\n")
    print("| course | " + " | ".join(c.replace("-d", " d").replace("-t", " t") for c in columns)
          + " |")
    print("| --- |" + " --- |" * len(columns))
    totals = [0.0] * len(columns)
    for world, path in rows:
        ms = [summary(c, world, path) for c in columns]
        for k, m in enumerate(ms):
            totals[k] += m["cross_track_rms_m"]
        print(f"| {world} `{path}` | " + " | ".join(cell(m) for m in ms) + " |")
    print("| sum of RMS | " + " | ".join(f"{v:.3f}" for v in totals) + " |")
else:
    rates = (240, 480, 1000)
    print("| course | tracker | RMS cross-track at 240 / 480 / 1000 Hz [m] | time [s] | "
          "mean slip [m/s] |")
    print("| --- | --- | --- | --- | --- |")
    worst_rms = worst_time = 0.0
    for world, path in rows:
        for tracker in ("pure-pursuit", "stanley"):
            ms = [summary(f"{tracker}-{hz}", world, path) for hz in rates]
            rms = [m["cross_track_rms_m"] for m in ms]
            time = [m["time_to_finish_s"] for m in ms]
            slip = [m["mean_slip_m_s"] for m in ms]
            worst_rms = max(worst_rms, max(rms) - min(rms))
            worst_time = max(worst_time, (max(time) - min(time)) / min(time))
            late = [m["status"] for m in ms if m["status"] != "arrived"]
            print(f"| {world} `{path}` | {tracker} | " + " / ".join(f"{v:.3f}" for v in rms) +
                  (f" ({', '.join(late)})" if late else "") + " | " +
                  " / ".join(f"{v:.1f}" for v in time) + " | " +
                  " / ".join(f"{v:.3f}" for v in slip) + " |")
    print(f"\nLargest spread over the three rates: RMS cross-track {worst_rms:.3f} m, time to the "
          f"end {100 * worst_time:.1f} %.")

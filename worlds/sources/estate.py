#!/usr/bin/env python3
"""Writes worlds/estate.yaml: a 300 x 300 m estate of rolling ground, copses, hamlets of
buildings, rocks, poles and field walls, large enough that a scanning planner is still finding
new ground after a simulated hour (the soak of docs/reliability.md). The layout is drawn on a
jittered 20 m grid from a fixed seed, so the file is the same on every run. Standard library only:
  python3 worlds/sources/estate.py worlds/estate.yaml
"""
import math
import random
import sys

HALF = 150.0  # the region's half width [m]
CELL = 20.0  # layout grid [m]
SPAWN_CLEAR = 12.0  # nothing within this of the spawn at the origin [m]


def tree(rng, x, y):
    height = rng.uniform(6.0, 12.0)
    return ("type: tree", f"position: [{x:.1f}, {y:.1f}, 0]", f"height: {height:.1f}",
            f"crown_radius: {rng.uniform(1.3, 2.4):.1f}", f"trunk_radius: {rng.uniform(0.15, 0.3):.2f}")


def copse(rng, cx, cy):
    """Four to nine trees within 7 m of a centre, at least 3.5 m apart."""
    placed = []
    for _ in range(rng.randint(4, 9)):
        for _attempt in range(20):
            x, y = cx + rng.uniform(-7, 7), cy + rng.uniform(-7, 7)
            if all(math.hypot(x - px, y - py) >= 3.5 for px, py in placed):
                placed.append((x, y))
                break
    return [tree(rng, x, y) for x, y in placed]


def hamlet(rng, cx, cy):
    """One to three buildings 9 m apart, their bases sunk 0.4 m so that no downhill edge floats."""
    count = rng.randint(1, 3)
    out = []
    for k in range(count):
        x = cx + (k - (count - 1) / 2) * 9.0
        out.append(("type: box", "class: building", f"position: [{x:.1f}, {cy + rng.uniform(-2, 2):.1f}, -0.4]",
                    f"yaw_deg: {rng.uniform(-15, 15):.0f}",
                    f"size: [{rng.uniform(4, 7):.1f}, {rng.uniform(4, 9):.1f}, {rng.uniform(3.5, 8.0):.1f}]"))
    return out


def rocks(rng, cx, cy):
    return [("type: sphere", f"position: [{cx + rng.uniform(-6, 6):.1f}, {cy + rng.uniform(-6, 6):.1f}, -0.3]",
             f"radius: {rng.uniform(0.6, 1.8):.1f}") for _ in range(rng.randint(2, 5))]


def field_wall(rng, cx, cy):
    """A dry-stone wall sunk 0.8 m, its whole length on the ground on slopes of up to 6 degrees."""
    return [("type: wall", f"position: [{cx:.1f}, {cy:.1f}, -0.8]", f"yaw_deg: {rng.uniform(0, 180):.0f}",
             f"length: {rng.uniform(8, 16):.1f}", f"height: {rng.uniform(1.8, 2.6):.1f}", "thickness: 0.4")]


def poles(rng, cx, cy):
    yaw = rng.uniform(0, math.pi)
    return [("type: cylinder", f"position: [{cx + d * math.cos(yaw):.1f}, {cy + d * math.sin(yaw):.1f}, -0.1]",
             "radius: 0.15", f"height: {rng.uniform(6, 9):.1f}") for d in (-12, 0, 12)]


def layout(rng):
    """Per grid cell, one feature or open ground (about 40 % of the cells stay open)."""
    features = [(copse, 0.30), (hamlet, 0.10), (rocks, 0.10), (field_wall, 0.06), (poles, 0.04)]
    objects = []
    steps = int(2 * HALF / CELL)
    for i in range(steps):
        for j in range(steps):
            cx = -HALF + (i + 0.5) * CELL + rng.uniform(-3, 3)
            cy = -HALF + (j + 0.5) * CELL + rng.uniform(-3, 3)
            if math.hypot(cx, cy) < SPAWN_CLEAR + 10:
                continue
            draw, acc = rng.random(), 0.0
            for make, share in features:
                acc += share
                if draw < acc:
                    objects += make(rng, cx, cy)
                    break
    edge = HALF - 2
    return [o for o in objects if all(abs(float(v)) <= edge for v in o_xy(o))]


def o_xy(obj):
    position = next(f for f in obj if f.startswith("position:"))
    return position.split("[")[1].split(",")[:2]


def main(path):
    rng = random.Random(2026)
    objects = layout(rng)
    lines = [
        "# Soak world (docs/reliability.md): a 300 x 300 m estate, written by worlds/sources/estate.py.",
        "name: estate",
        f'description: "300 x 300 m estate: rolling ground, {len(objects)} objects in copses, hamlets, rocks, walls, poles"',
        "terrain:",
        "  heightfield: {size: [310, 310], resolution: 0.5, relief: 4.0, feature_size: 45.0, slope_deg: 0, seed: 2026}",
        "  friction: 1.0",
        "objects:",
    ]
    for k, obj in enumerate(objects, 1):
        lines.append("  - {" + ", ".join((f"name: o{k}",) + obj) + "}")
    lines += [
        "robot:",
        "  spawn: {x: 0, y: 0, yaw_deg: 0}",
        "sensor: pandar40p",
        f"camera: {{position: [-{HALF + 40:.0f}, -{HALF + 40:.0f}, 140], target: [0, 0, 0]}}",
        "region:",
        f"  polygon: [[-{HALF:.0f}, -{HALF:.0f}], [{HALF:.0f}, -{HALF:.0f}], [{HALF:.0f}, {HALF:.0f}], [-{HALF:.0f}, {HALF:.0f}]]",
    ]
    with open(path, "w", encoding="utf-8") as out:
        out.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: estate.py OUT.yaml")
    main(sys.argv[1])

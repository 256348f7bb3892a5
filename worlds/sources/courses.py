#!/usr/bin/env python3
"""Writes the standard tracking courses of worlds/paths/ (x,y CSV files for `autoscan track
--path`), each starting at the origin heading +x. Their geometry: worlds/paths/README.md.
Standard library only:
  python3 worlds/sources/courses.py worlds/paths
"""
import math
import os
import sys


def circle(radius, segments=100):
    """Counter-clockwise about (0, radius), closed: segments + 1 points."""
    return [(radius * math.sin(2 * math.pi * k / segments),
             radius * (1 - math.cos(2 * math.pi * k / segments))) for k in range(segments + 1)]


def line(length, step=0.5):
    return [(k * step, 0.0) for k in range(int(round(length / step)) + 1)]


def figure_eight(radius, segments=100):
    """A counter-clockwise circle about (0, radius), then a clockwise one about (0, -radius)."""
    left = circle(radius, segments)
    right = [(x, -y) for x, y in circle(radius, segments)]
    return left + right[1:]


def slalom(amplitude, wavelength, length, lead_in, step=0.25):
    """A straight lead-in along +x, then y = amplitude sin(2 pi (x - lead_in) / wavelength)."""
    out = [(k * step, 0.0) for k in range(int(round(lead_in / step)))]
    return out + [(lead_in + k * step, amplitude * math.sin(2 * math.pi * k * step / wavelength))
                  for k in range(int(round(length / step)) + 1)]


def u_turn(straight, radius, step=0.5, segments=40):
    out = [(k * step, 0.0) for k in range(int(round(straight / step)) + 1)]
    for k in range(1, segments + 1):
        a = math.pi * k / segments
        out.append((straight + radius * math.sin(a), radius * (1 - math.cos(a))))
    out += [(straight - k * step, 2 * radius) for k in range(1, int(round(straight / step)) + 1)]
    return out


def spiral(start_radius, end_radius, turns, segments=200):
    """Counter-clockwise about (0, start_radius), the radius falling linearly with the angle."""
    out = []
    for k in range(segments + 1):
        a = 2 * math.pi * turns * k / segments
        r = start_radius + (end_radius - start_radius) * k / segments
        out.append((r * math.sin(a), start_radius - r * math.cos(a)))
    return out


COURSES = {
    "line20": ("A 20 m straight line along +x, a point every 0.5 m.", line(20.0)),
    "circle2": ("A 2 m circle starting at the origin heading +x, counter-clockwise (100 points).",
                circle(2.0)),
    "circle5": ("A 5 m circle starting at the origin heading +x, counter-clockwise (100 points), "
                "for autoscan track.", circle(5.0)),
    "circle10": ("A 10 m circle starting at the origin heading +x, counter-clockwise "
                 "(100 points).", circle(10.0)),
    "figure8": ("A figure eight of two 4 m circles meeting at the origin: counter-clockwise, then "
                "clockwise.", figure_eight(4.0)),
    "slalom": ("A slalom: 4 m straight, then y = 1.5 sin(2 pi (x - 4) / 8) over 32 m (gates 4 m "
               "apart).", slalom(1.5, 8.0, 32.0, 4.0)),
    "uturn": ("A U-turn: 8 m ahead, a half circle of 2 m to the left, 8 m back.",
              u_turn(8.0, 2.0)),
    "spiral": ("A tightening spiral: two counter-clockwise turns, the radius falling from 8 m to "
               "2 m.", spiral(8.0, 2.0, 2.0)),
}


def main(folder):
    for name, (comment, points) in COURSES.items():
        path = os.path.join(folder, name + ".csv")
        with open(path + ".tmp", "w") as out:
            out.write(f"# {comment}\nx,y\n")
            for x, y in points:
                out.write(f"{x:.4f},{y:.4f}\n")
        os.replace(path + ".tmp", path)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "worlds/paths")

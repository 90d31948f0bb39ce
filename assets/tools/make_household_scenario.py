#!/usr/bin/env python3
"""Writes scenarios/household.yaml from assets/household.yaml: every household
object with a usable resting pose, each pose weighted by its drop
probability, random pushes. Rerunning it reproduces the committed file byte
for byte (the catalogue's order, 6 significant digits).

Usage: python3 assets/tools/make_household_scenario.py
"""
import os

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

HEADER = """\
# Pushes of the 73 household objects (assets/household.yaml, imported by
# `agpush catalogue import` from ../shared/data/household; README "Household
# objects"). Every object with a usable resting pose, weight 1, each usable
# pose weighted by its drop probability (the share of 200 random drops that
# settled in it); random push lines; friction 0.4 x [0.75, 1.25] and mass
# x [0.8, 1.25]; the paper's camera and kinect-v1 noise. Written by
# assets/tools/make_household_scenario.py: edit that, not this file.
name: household
seed: 2026
catalogue: ../assets/household.yaml
mixture:
  count: 10000
  objects:
"""

FOOTER = """\
  categories: {random: 1}
start:
  x: [-0.10, 0.10]
  y: [0.70, 0.82]
  yaw_deg: [-180, 180]
push:
  speed: [0.10, 0.20]
  distance_past_contact: [0.08, 0.14]
  approach_distance: 0.03
  direction_jitter_deg: 5
  lateral_jitter: 0.01
  vertical_jitter: 0.01
  tracker_jitter: 0.0005
randomisation:
  friction: [0.75, 1.25]
  mass: [0.8, 1.25]
  scale: [1, 1]
camera:
  height: 0.6
  look_at_distance: 0.75
noise: {model: kinect-v1, scale: 1.0}
"""


def main():
    with open(os.path.join(ROOT, "assets", "household.yaml")) as f:
        catalogue = yaml.safe_load(f)
    lines = []
    for o in catalogue["objects"]:
        poses = [p for p in o["poses"] if p.get("usable", True)]
        if not poses:
            continue
        weights = ", ".join(f"{p['name']}: {p['probability']:.6g}" for p in poses)
        lines.append(f"    - {{object: {o['name']}, weight: 1, poses: {{{weights}}}}}\n")
    with open(os.path.join(ROOT, "scenarios", "household.yaml"), "w") as f:
        f.write(HEADER + "".join(lines) + FOOTER)


if __name__ == "__main__":
    main()

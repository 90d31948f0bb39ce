#!/usr/bin/env python3
"""Writes scenarios/household.yaml from assets/household.yaml: every household
object with a usable resting pose, each pose weighted by its drop
probability, random pushes. Also the split into training and test objects
for learning on unseen objects: scenarios/household-split.yaml,
household-train.yaml and household-test.yaml. Rerunning it reproduces the
committed files byte for byte (the catalogue's order, 6 significant digits).

Usage: python3 assets/tools/make_household_scenario.py
"""
import hashlib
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


SPLIT_HEADER = """\
# The household objects with a usable pose, split about four to one into
# training and test objects for learning on objects never seen in training
# (README "Learning on unseen objects"). Scans of one shape (a colour
# variant, a second copy: same kind, volume and principal inertias within
# 6 %) form a `group` and stay on one side, so no test shape is in training
# under another name. In each kind, round(groups / 5) groups, at least one,
# go to test when the kind has two groups or more (a kind of one shape, as
# the three cups, trains only); which ones is fixed by a hash of the group's
# name. Training objects are listed in their nesting order (a sweep's first
# N objects): round-robin over the kinds, so that the first few already
# cover many kinds. Written by assets/tools/make_household_scenario.py: edit
# that, not this file.
catalogue: ../assets/household.yaml
objects:
"""

SIDE_HEADER = """\
# Pushes of the household {side} objects of scenarios/household-split.yaml,
# otherwise as scenarios/household.yaml ({purpose}). Written by
# assets/tools/make_household_scenario.py: edit that, not this file.
name: household-{side}
seed: {seed}
catalogue: ../assets/household.yaml
mixture:
  count: {count}
  objects:
"""


def mixture_line(o):
    poses = [p for p in o["poses"] if p.get("usable", True)]
    weights = ", ".join(f"{p['name']}: {p['probability']:.6g}" for p in poses)
    return f"    - {{object: {o['name']}, weight: 1, poses: {{{weights}}}}}\n"


def same_shape(a, b):
    def close(x, y):
        return abs(x - y) <= 0.06 * max(abs(x), abs(y))

    ia, ib = sorted(a["solid"]["inertia_per_kg"][:3]), sorted(b["solid"]["inertia_per_kg"][:3])
    return (a["kind"] == b["kind"] and close(a["solid"]["volume"], b["solid"]["volume"])
            and all(close(x, y) for x, y in zip(ia, ib)))


def shape_groups(objects):
    """Groups of one shape, each named by its first member in catalogue order."""
    group = {}
    for i, o in enumerate(objects):
        group[o["name"]] = o["name"]
        for p in objects[:i]:
            if same_shape(o, p):
                group[o["name"]] = group[p["name"]]
                break
    return group


def rank(name):
    return hashlib.sha256(name.encode()).hexdigest()


def split(objects):
    group = shape_groups(objects)
    side = {}
    for kind in sorted({o["kind"] for o in objects}):
        groups = sorted({group[o["name"]] for o in objects if o["kind"] == kind}, key=rank)
        test = max(1, round(len(groups) / 5)) if len(groups) >= 2 else 0
        for i, g in enumerate(groups):
            side[g] = "test" if i < test else "train"
    return group, {o["name"]: side[group[o["name"]]] for o in objects}


def nesting_order(objects, names):
    """Round-robin over the kinds (alphabetical), each kind's objects by hash."""
    by_kind = {}
    for o in objects:
        if o["name"] in names:
            by_kind.setdefault(o["kind"], []).append(o["name"])
    queues = [sorted(v, key=rank) for _, v in sorted(by_kind.items())]
    order = []
    while any(queues):
        for q in queues:
            if q:
                order.append(q.pop(0))
    return order


def main():
    with open(os.path.join(ROOT, "assets", "household.yaml")) as f:
        catalogue = yaml.safe_load(f)
    usable = [o for o in catalogue["objects"] if any(p.get("usable", True) for p in o["poses"])]
    with open(os.path.join(ROOT, "scenarios", "household.yaml"), "w") as f:
        f.write(HEADER + "".join(mixture_line(o) for o in usable) + FOOTER)

    group, side = split(usable)
    by_name = {o["name"]: o for o in usable}
    train = nesting_order(usable, {n for n, s in side.items() if s == "train"})
    test = nesting_order(usable, {n for n, s in side.items() if s == "test"})
    lines = [f"  - {{object: {n}, kind: {by_name[n]['kind']}, side: {side[n]}, group: {group[n]}}}\n"
             for n in train + test]
    with open(os.path.join(ROOT, "scenarios", "household-split.yaml"), "w") as f:
        f.write(SPLIT_HEADER + "".join(lines))
    for name, names, seed, count, purpose in (
            ("train", train, 2026, 100000, "the training side; nested subsets of it train the sweep's cells"),
            ("test", test, 2027, 5000, "the fixed test set of the sweep's cells: another seed, other objects")):
        with open(os.path.join(ROOT, "scenarios", f"household-{name}.yaml"), "w") as f:
            f.write(SIDE_HEADER.format(side=name, seed=seed, count=count, purpose=purpose) +
                    "".join(mixture_line(by_name[n]) for n in names) + FOOTER)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Writes the hand-chosen straight pushes of the real-data fixture.

Each push is a fingertip trajectory at 60 Hz and 0.15 m/s, recorded in the
Kinect's camera frame (a tracker registered to the camera), that starts 6 cm
in front of an object's visible face and pushes 9 cm along the table's +y,
through a contact point chosen by hand on the segmented objects of the two
real PCL scenes. The table frame of each scene, X_WC below, is what
agpush's EstimateTableFrame fits to the scene (camera heights 0.464 m and
0.529 m); the importer fits it again and carries the trajectories back.

Run once: python3 make_pushes.py; the CSVs are committed.
"""
import os

# Camera pose in the table frame (rotation rows, then translation), per scene.
SCENES = {
    "milk": ([[0.999976, 0.00699053, 0.0],
              [0.00398806, -0.570481, 0.821301],
              [0.00574133, -0.821281, -0.570495]], [0.0, 0.0, 0.464336]),
    "mug": ([[0.999814, 0.0193019, 0.0],
             [0.0105322, -0.545554, 0.838009],
             [0.0161752, -0.837853, -0.545656]], [0.0, 0.0, 0.528509]),
}

# name: (scene, contact x, front face y, contact z) in the table frame [m].
PUSHES = {
    "milk_centre": ("milk", -0.064, 0.678, 0.06),
    "milk_top": ("milk", -0.064, 0.678, 0.21),
    "milk_right": ("milk", -0.005, 0.678, 0.10),
    "milk_left": ("milk", -0.125, 0.678, 0.10),
    "clorox_centre": ("milk", 0.165, 0.600, 0.05),
    "clorox_top": ("milk", 0.160, 0.610, 0.20),
    "detergent_right": ("milk", -0.180, 0.520, 0.07),
    "detergent_left": ("milk", -0.255, 0.520, 0.07),
    "mug_centre": ("mug", 0.055, 0.566, 0.04),
    "mug_top": ("mug", 0.055, 0.566, 0.09),
    "mug_right": ("mug", 0.095, 0.575, 0.05),
    "mug_left": ("mug", 0.020, 0.575, 0.05),
}


def to_camera(scene, p_w):
    rows, t = SCENES[scene]
    d = [p_w[i] - t[i] for i in range(3)]
    # p_C = R^T (p_W - t): R's columns are the camera axes in W.
    return [sum(rows[i][j] * d[i] for i in range(3)) for j in range(3)]


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    for name, (scene, x, y_front, z) in PUSHES.items():
        lines = ["t,x,y,z"]
        for k in range(61):
            t = k / 60.0
            p_w = [x, y_front - 0.06 + 0.15 * t, z]
            lines.append("%.6f,%.6f,%.6f,%.6f" % tuple([t] + to_camera(scene, p_w)))
        with open(os.path.join(here, "pushes", name + ".csv"), "w") as f:
            f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()

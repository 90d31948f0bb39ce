#!/usr/bin/python3
"""Reads an agpush dataset with pandas and Open3D only, no agpush code, and
prints what it found as JSON, for tests/e2e/python_readers_test.cc to check
against agpush's own readers.

usage: read_dataset.py DIR SAMPLE_ID
"""
import json
import sys

import numpy as np
import open3d as o3d
import pandas as pd

root, sample = sys.argv[1], int(sys.argv[2])
samples = pd.read_csv(f"{root}/samples.csv", dtype={"id": str})
row = samples[samples["id"].astype(int) == sample].iloc[0]
ident = row["id"]
bucket = f"{sample // 1000:05d}"

cloud_path = f"{root}/clouds/{bucket}/{ident}.pcd"
cloud = np.asarray(o3d.io.read_point_cloud(cloud_path).points)
viewpoint = None
with open(cloud_path, "rb") as f:  # the PCD header is text up to DATA
    for line in f:
        words = line.decode("ascii").split()
        if words and words[0] == "VIEWPOINT":
            viewpoint = [float(w) for w in words[1:]]
        if words and words[0] == "DATA":
            break

trajectory = pd.read_csv(f"{root}/trajectories/{bucket}/{ident}.csv")
poses = pd.read_csv(f"{root}/poses/{bucket}/{ident}.csv")

print(json.dumps({
    "rows": int(len(samples)),
    "columns": list(samples.columns),
    "labels": samples["label"].tolist(),
    "reason_empty": bool(samples["reason"].isna().all()),
    "seed": str(row["seed"]),
    "points_column": int(row["points"]),
    "cloud_points": int(len(cloud)),
    "cloud_first": cloud[0].tolist(),
    "cloud_mean": cloud.mean(axis=0).tolist(),
    "viewpoint": viewpoint,
    "trajectory_rows": int(len(trajectory)),
    "trajectory_first": trajectory.iloc[0][["t", "x", "y", "z"]].tolist(),
    "poses_columns": list(poses.columns),
    "poses_last": poses.iloc[-1].tolist(),
}))

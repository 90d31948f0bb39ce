#!/usr/bin/env python3
"""A ROS 1 bag of pushes from a depth PNG, its pinhole and fingertip CSVs,
written with Debian's python3-rosbag (the test fixture of import-real's bag
form, issue 31). The frame and its CameraInfo are stamped at 1 s; push k's
fingertip messages at 2 + 10 k + t for each row t,x,y,z of its CSV (camera
frame), so its window is [2 + 10 k, 2 + 10 k + last t].

Usage: make_bag.py OUT.bag PNG FX FY CX CY CSV... [--encoding 16UC1|32FC1]
       [--cloud [--unorganised]]
       [--fingertip point|pose|tf] [--frame camera_depth_optical_frame]"""
import argparse
import csv

import genpy
import numpy as np
import rosbag
from geometry_msgs.msg import PointStamped, PoseStamped, TransformStamped
from PIL import Image as PilImage
from sensor_msgs.msg import CameraInfo, CompressedImage, Image, PointCloud2, PointField
from tf2_msgs.msg import TFMessage


def stamp(seconds):
    ns = int(round(seconds * 1e9))
    return genpy.Time(ns // 1_000_000_000, ns % 1_000_000_000)


def cloud_of(mm, a, t0):
    h, w = mm.shape
    z = mm.astype(np.float64) * 0.001
    u, v = np.meshgrid(np.arange(w), np.arange(h))
    xyz = np.stack([(u - a.cx) * z / a.fx, (v - a.cy) * z / a.fy, z, np.full(z.shape, 7.0)], axis=-1).astype("<f4")
    xyz[mm == 0, :3] = np.nan
    m = PointCloud2()
    m.header.stamp, m.header.frame_id = t0, a.frame
    m.fields = [PointField(name, 4 * i, PointField.FLOAT32, 1) for i, name in enumerate(["x", "y", "z", "intensity"])]
    m.is_bigendian, m.point_step = False, 16
    if a.unorganised:  # the valid points only, in row order, as one row
        xyz = xyz[mm != 0]
        h, w = 1, xyz.shape[0]
    m.height, m.width = h, w
    m.row_step, m.is_dense = 16 * w, bool(a.unorganised)
    m.data = xyz.tobytes()
    return m


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("out")
    p.add_argument("png")
    p.add_argument("fx", type=float)
    p.add_argument("fy", type=float)
    p.add_argument("cx", type=float)
    p.add_argument("cy", type=float)
    p.add_argument("csv", nargs="+")
    p.add_argument("--encoding", default="16UC1", choices=["16UC1", "32FC1", "8UC1"])
    p.add_argument("--compressed", action="store_true", help="the depth as a CompressedImage (refused by agpush)")
    p.add_argument("--cloud", action="store_true",
                   help="the frame as an organised PointCloud2 (x y z float32 and an intensity agpush ignores)")
    p.add_argument("--unorganised", action="store_true", help="with --cloud: the valid points only, as one row")
    p.add_argument("--fingertip", default="point", choices=["point", "pose", "tf"])
    p.add_argument("--frame", default="camera_depth_optical_frame")
    p.add_argument("--fingertip-frame", help="the fingertip messages' frame_id (default: --frame)")
    a = p.parse_args()
    tip_frame = a.fingertip_frame or a.frame

    mm = np.array(PilImage.open(a.png), dtype=np.uint16)
    h, w = mm.shape
    t0 = stamp(1.0)
    image = Image()
    image.header.stamp = t0
    image.header.frame_id = a.frame
    image.height, image.width = h, w
    image.is_bigendian = 0
    if a.encoding == "16UC1":
        image.encoding, image.step = "16UC1", 2 * w
        image.data = mm.astype("<u2").tobytes()
    elif a.encoding == "8UC1":  # not a depth encoding agpush reads
        image.encoding, image.step = "8UC1", w
        image.data = (mm // 256).astype(np.uint8).tobytes()
    else:  # metres, as float32(mm * 0.001): what agpush makes of the millimetres
        metres = (mm.astype(np.float64) * 0.001).astype("<f4")
        metres[mm == 0] = np.nan
        image.encoding, image.step = "32FC1", 4 * w
        image.data = metres.tobytes()
    info = CameraInfo()
    info.header.stamp = t0
    info.header.frame_id = a.frame
    info.height, info.width = h, w
    info.distortion_model = "plumb_bob"
    info.D = [0.0] * 5
    info.K = [a.fx, 0, a.cx, 0, a.fy, a.cy, 0, 0, 1]
    info.P = [a.fx, 0, a.cx, 0, 0, a.fy, a.cy, 0, 0, 0, 1, 0]
    with rosbag.Bag(a.out, "w") as bag:
        bag.write("/camera/depth/camera_info", info, t0)
        if a.cloud:
            bag.write("/camera/depth/points", cloud_of(mm, a, t0), t0)
        elif a.compressed:
            c = CompressedImage()
            c.header = image.header
            c.format = "16UC1; compressedDepth"
            c.data = image.data
            bag.write("/camera/depth/image_raw", c, t0)
        else:
            bag.write("/camera/depth/image_raw", image, t0)
        for k, path in enumerate(a.csv):
            start = 2 + 10 * k
            with open(path) as f:
                rows = list(csv.DictReader(f))
            for row in rows:
                t = stamp(start + float(row["t"]))
                x, y, z = (float(row[c]) for c in "xyz")
                if a.fingertip == "point":
                    m = PointStamped()
                    m.header.stamp, m.header.frame_id = t, tip_frame
                    m.point.x, m.point.y, m.point.z = x, y, z
                    bag.write("/tracker/fingertip", m, t)
                elif a.fingertip == "pose":
                    m = PoseStamped()
                    m.header.stamp, m.header.frame_id = t, a.frame
                    m.pose.position.x, m.pose.position.y, m.pose.position.z = x, y, z
                    m.pose.orientation.w = 1.0
                    bag.write("/tracker/fingertip", m, t)
                else:
                    m = TransformStamped()
                    m.header.stamp, m.header.frame_id, m.child_frame_id = t, a.frame, "fingertip"
                    m.transform.translation.x, m.transform.translation.y, m.transform.translation.z = x, y, z
                    m.transform.rotation.w = 1.0
                    bag.write("/tf", TFMessage([m]), t)


if __name__ == "__main__":
    main()

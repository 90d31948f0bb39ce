"""Train on a simulated dataset; predict a real Kinect push whose cloud Open3D reads.
Usage: train_predict.py DATASET CLOUD.pcd PUSH.csv (PUSH: the fingertip, t,x,y,z)"""
import sys
import numpy as np, open3d, agpush

dataset, cloud_path, push_path = sys.argv[1:4]
model = agpush.train(dataset, "agsf", trees=60, seed=3)
points = np.asarray(open3d.io.read_point_cloud(cloud_path).points)
header = open(cloud_path, "rb").read(1024).split(b"\n")  # Open3D drops VIEWPOINT, the camera pose
viewpoint = [float(v) for line in header if line.startswith(b"VIEWPOINT") for v in line.split()[1:]]
trajectory = np.loadtxt(push_path, delimiter=",", skiprows=1)
print(model.predict(points, viewpoint, trajectory=trajectory), model.predict_proba(points, viewpoint, trajectory=trajectory))

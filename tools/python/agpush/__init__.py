"""agpush from Python: the same C++ code as the `agpush` CLI, with numpy arrays.

Descriptors:  describe, descriptor_names, feature_names, read_cloud
Datasets:     Dataset (samples, cloud, depth, features, iter_samples), write_cloud,
              write_depth_png, write_trajectory, write_poses
Learning:     train, load_model, Model (predict, predict_proba, plan, save)
Simulation:   simulate, Simulator

Clouds are (N, 3) float32 arrays in the table frame with a PCD VIEWPOINT
7-vector `x y z qw qx qy qz` (the camera pose). Bad values raise ValueError,
file problems OSError, each with agpush's message. Long calls release the GIL.
"""

from ._core import (  # noqa: F401
    Dataset,
    Model,
    Simulator,
    __version__,
    describe,
    descriptor_names,
    feature_names,
    load_model,
    read_cloud,
    simulate,
    train,
    write_cloud,
    write_depth_png,
    write_poses,
    write_trajectory,
)


def _samples_frame(self):
    """samples.csv as a pandas DataFrame (needs pandas), one row per sample."""
    import pandas

    return pandas.DataFrame(self.samples())


def _iter_samples(self, valid_only=False, depth=False):
    """The samples in id order, one dict each, read as needed (from either
    layout: a tar pack's members are read in place, nothing is unpacked):
    id, label, status, cloud (points, viewpoint) or None, trajectory, poses,
    and depth (uint16 millimetres, or None) when `depth` is set."""
    samples = self.samples()
    for k, sample_id in enumerate(samples["id"]):
        if valid_only and samples["status"][k] != "valid":
            continue
        sample = {
            "id": int(sample_id),
            "label": str(samples["label"][k]),
            "status": str(samples["status"][k]),
            "cloud": self.cloud(int(sample_id)) if samples["points"][k] > 0 else None,
            "trajectory": self.trajectory(int(sample_id)),
            "poses": self.poses(int(sample_id)),
        }
        if depth:
            sample["depth"] = self.depth(int(sample_id)) if samples["points"][k] > 0 else None
        yield sample


Dataset.samples_frame = _samples_frame
Dataset.iter_samples = _iter_samples
Dataset.__iter__ = lambda self: _iter_samples(self)

__all__ = [
    "Dataset", "Model", "Simulator", "describe", "descriptor_names", "feature_names", "load_model",
    "read_cloud", "simulate", "train", "write_cloud", "write_depth_png", "write_poses", "write_trajectory",
]

"""agpush from Python: the same C++ code as the `agpush` CLI, with numpy arrays.

Descriptors:  describe, descriptor_names, feature_names, read_cloud
Datasets:     Dataset, write_cloud, write_depth_png, write_trajectory, write_poses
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


Dataset.samples_frame = _samples_frame

__all__ = [
    "Dataset", "Model", "Simulator", "describe", "descriptor_names", "feature_names", "load_model",
    "read_cloud", "simulate", "train", "write_cloud", "write_depth_png", "write_poses", "write_trajectory",
]

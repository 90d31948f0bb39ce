"""agpush from Python: the same C++ code as the `agpush` CLI, with numpy arrays.

Descriptors:  describe, descriptor_names, feature_names, read_cloud
Datasets:     Dataset (samples, cloud, depth, features, iter_samples), write_cloud,
              write_depth_png, write_trajectory, write_poses
Learning:     train, load_model, Model (predict, predict_proba, plan, save,
              feature_importances_); RandomForestClassifier and
              RandomForestRegressor (agpush's forest on numpy matrices with
              scikit-learn's conventions, agpush.forest)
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


import os as _os  # noqa: E402

from ._core import _set_assets_dir, assets_dir  # noqa: E402,F401

# An installed package (pip install .) carries the catalogues and meshes
# beside itself; the build tree's module uses the source tree's.
if _os.path.isfile(_os.path.join(_os.path.dirname(__file__), "assets", "objects.yaml")):
    _set_assets_dir(_os.path.join(_os.path.dirname(__file__), "assets"))

from .forest import NotFittedError, RandomForestClassifier, RandomForestRegressor  # noqa: E402,F401

import numpy as _np  # noqa: E402


def _samples_frame(self):
    """samples.csv as a pandas DataFrame, one row per sample.

    Returns
    -------
    pandas.DataFrame

    Raises
    ------
    ImportError
        Without pandas (Debian: apt install python3-pandas).
    """
    try:
        import pandas
    except ImportError as e:
        raise ImportError(
            "Dataset.samples_frame needs pandas: apt install python3-pandas (or pip install pandas); "
            "Dataset.samples() gives the same columns as numpy arrays without it"
        ) from e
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


def _getitem(self, i):
    """The sample at position i of samples.csv (negative counts from the end),
    as iter_samples gives it; depth on demand via Dataset.depth(record["id"])."""
    if not isinstance(i, (int, _np.integer)) or isinstance(i, bool):
        raise TypeError(f"Dataset indices must be integers, got {type(i).__name__}")
    n = len(self)
    k = int(i) + n if i < 0 else int(i)
    if not 0 <= k < n:
        raise IndexError(f"sample position {i} is out of range for a dataset of {n} samples")
    samples = self.samples()
    sample_id = int(samples["id"][k])
    return {
        "id": sample_id,
        "label": str(samples["label"][k]),
        "status": str(samples["status"][k]),
        "cloud": self.cloud(sample_id) if samples["points"][k] > 0 else None,
        "trajectory": self.trajectory(sample_id),
        "poses": self.poses(sample_id),
    }


Dataset.samples_frame = _samples_frame
Dataset.iter_samples = _iter_samples
Dataset.__iter__ = lambda self: _iter_samples(self)
Dataset.__getitem__ = _getitem

_predict_one = Model.predict
_predict_proba_one = Model.predict_proba


def _batch_rows(model, batch):
    """The model's rows of a Dataset (its valid, describable samples) or of a
    list of pushes; each list item a dict (points and viewpoint, or cloud =
    (points, viewpoint), with push, trajectory and contact) or a tuple
    (points, viewpoint, push)."""
    if isinstance(batch, Dataset):
        X, _, _ = batch.features(model.descriptor)
        return X
    rows = []
    for k, item in enumerate(batch):
        if isinstance(item, dict):
            points, viewpoint = item["cloud"] if "cloud" in item else (item["points"], item["viewpoint"])
            kw = {key: item[key] for key in ("push", "trajectory", "contact") if item.get(key) is not None}
        elif isinstance(item, (tuple, list)) and len(item) == 3:
            points, viewpoint, kw = item[0], item[1], {"push": item[2]}
        else:
            raise TypeError(f"batch item {k}: expected a dict or a (points, viewpoint, push) tuple, got {type(item).__name__}")
        rows.append(describe(points, viewpoint, descriptors=[model.descriptor], **kw)[model.descriptor])
    if not rows:
        raise ValueError("the batch is empty")
    return _np.vstack(rows).astype(_np.float32)


def _is_batch(x):
    return isinstance(x, Dataset) or (isinstance(x, (list, tuple)) and len(x) > 0 and
                                      isinstance(x[0], (dict, tuple, list)))


def _predict(self, points, viewpoint=None, push=None, trajectory=None, contact=None):
    """The predicted class name (regression: the value).

    Parameters
    ----------
    points : (N, 3) array, or a batch
        One cloud (with viewpoint and push, or trajectory with an optional
        contact), or a batch: a Dataset or a list of pushes (see
        Model.predict_proba).
    viewpoint, push, trajectory, contact
        As for describe; not used with a batch.

    Returns
    -------
    str or float for one cloud; numpy.ndarray of shape (n,) for a batch
    """
    if not _is_batch(points):
        return _predict_one(self, points, viewpoint, push=push, trajectory=trajectory, contact=contact)
    X = _batch_rows(self, points)
    if self.target != "label":
        return self._rows_value(X)
    return _np.asarray(self.classes)[_np.argmax(self._rows_proba(X), axis=1)]


def _predict_proba(self, points, viewpoint=None, push=None, trajectory=None, contact=None):
    """Vote fractions per class, in Model.classes order.

    Parameters
    ----------
    points : (N, 3) array, or a batch
        One cloud as for Model.predict, or a batch: a Dataset (its valid
        samples the descriptor describes, in id order) or a list whose items
        are dicts (points, viewpoint or cloud, and push, trajectory, contact)
        or (points, viewpoint, push) tuples.

    Returns
    -------
    numpy.ndarray of shape (k,) for one cloud, (n, k) for a batch
    """
    if not _is_batch(points):
        return _predict_proba_one(self, points, viewpoint, push=push, trajectory=trajectory, contact=contact)
    return self._rows_proba(_batch_rows(self, points))


Model.predict = _predict
Model.predict_proba = _predict_proba

__all__ = [
    "assets_dir", "Dataset", "Model", "NotFittedError", "RandomForestClassifier", "RandomForestRegressor", "Simulator", "describe", "descriptor_names", "feature_names", "load_model",
    "read_cloud", "simulate", "train", "write_cloud", "write_depth_png", "write_poses", "write_trajectory",
]

"""agpush.Dataset against the files themselves, read by pandas, Open3D and PIL."""
import numpy as np
import pandas
import pytest

import agpush
import support


@pytest.fixture(scope="module")
def dataset():
    return agpush.Dataset(support.SMOKE)


def valid_ids(dataset):
    ids = dataset.ids(valid_only=True)
    assert len(ids) >= 6
    return ids


def test_samples_equal_samples_csv(dataset):
    # Every field as text: empty fields stay "" and become NaN below.
    csv = pandas.read_csv(f"{support.SMOKE}/samples.csv", dtype=str, keep_default_na=False)
    samples = dataset.samples()
    assert len(dataset) == len(csv) == 9
    assert list(samples) == list(csv.columns)
    np.testing.assert_array_equal(dataset.ids(), csv["id"].astype(int).to_numpy())
    np.testing.assert_array_equal(samples["id"], dataset.ids())
    for column in ["object", "pose", "push_category", "label", "status", "reason"]:
        assert list(samples[column]) == [str(v) for v in csv[column]], column
    np.testing.assert_array_equal(samples["seed"], np.array([int(v) for v in csv["seed"]], dtype=np.uint64))
    for column in ["start_x", "mass", "disp_x", "yaw_change_deg", "travel_m", "contact_true_z"]:
        expected = pandas.to_numeric(csv[column], errors="coerce").to_numpy(dtype=float)
        np.testing.assert_array_equal(samples[column], expected, err_msg=column)
    frame = dataset.samples_frame()
    assert list(frame["label"]) == list(csv["label"])
    assert sorted(dataset.classes) == sorted(set(csv.loc[csv["status"] == "valid", "label"]))


def test_clouds_equal_open3d(dataset):
    import open3d

    for i in valid_ids(dataset)[:3]:
        points, viewpoint = dataset.cloud(i)
        path = f"{support.SMOKE}/clouds/00000/{i:08d}.pcd"
        np.testing.assert_array_equal(points, np.asarray(open3d.io.read_point_cloud(path).points, dtype=np.float32))
        same_points, same_viewpoint = agpush.read_cloud(path)
        np.testing.assert_array_equal(viewpoint, same_viewpoint)
        # By its 8-digit id as well as by index.
        np.testing.assert_array_equal(dataset.cloud(f"{i:08d}")[0], points)


def test_trajectories_poses_and_depth_equal_their_files(dataset):
    from PIL import Image

    i = valid_ids(dataset)[0]
    np.testing.assert_array_equal(
        dataset.trajectory(i), np.loadtxt(f"{support.SMOKE}/trajectories/00000/{i:08d}.csv", delimiter=",", skiprows=1))
    np.testing.assert_array_equal(
        dataset.poses(i), np.loadtxt(f"{support.SMOKE}/poses/00000/{i:08d}.csv", delimiter=",", skiprows=1))
    depth = dataset.depth(i)
    assert depth.dtype == np.uint16 and depth.shape == (480, 640)
    np.testing.assert_array_equal(depth, np.asarray(Image.open(f"{support.SMOKE}/depth/00000/{i:08d}.png")))
    assert 0 < np.count_nonzero(depth) < depth.size


def test_the_writers_reproduce_the_files(dataset, tmp_path):
    i = valid_ids(dataset)[1]
    name = f"00000/{i:08d}"
    agpush.write_cloud(str(tmp_path / "c.pcd"), *dataset.cloud(i))
    agpush.write_depth_png(str(tmp_path / "d.png"), dataset.depth(i))
    agpush.write_trajectory(str(tmp_path / "t.csv"), dataset.trajectory(i))
    agpush.write_poses(str(tmp_path / "p.csv"), dataset.poses(i))
    for mine, kind, ext in [("c.pcd", "clouds", "pcd"), ("d.png", "depth", "png"), ("t.csv", "trajectories", "csv"),
                            ("p.csv", "poses", "csv")]:
        assert support.read_bytes(tmp_path / mine) == support.read_bytes(f"{support.SMOKE}/{kind}/{name}.{ext}"), kind


def test_errors(dataset, tmp_path):
    with pytest.raises(OSError, match="nothing: no such dataset directory"):
        agpush.Dataset(str(tmp_path / "nothing"))
    with pytest.raises(ValueError, match="has no sample 99"):
        dataset.cloud(99)
    with pytest.raises(ValueError, match="'12x' is not a sample id"):
        dataset.trajectory("12x")
    with pytest.raises(ValueError, match=r"expected an \(N, 4\) array"):
        agpush.write_trajectory(str(tmp_path / "t.csv"), np.zeros((3, 3)))
    with pytest.raises(ValueError, match="compression must be in"):
        agpush.write_depth_png(str(tmp_path / "d.png"), np.zeros((4, 4), dtype=np.uint16), level=12)
    assert not (tmp_path / "d.png").exists()


def test_the_tar_layout_reads_like_the_files_layout_and_streams_in_id_order(dataset, tmp_path):
    import tarfile

    packed = str(tmp_path / "packed")
    support.cli("convert", support.SMOKE, "--layout", "tar", "--pack-size", "4", "--out", packed)
    tar = agpush.Dataset(packed)
    assert len(tar) == len(dataset)
    np.testing.assert_array_equal(tar.samples()["disp_x"], dataset.samples()["disp_x"])
    streamed = list(tar.iter_samples(depth=True))
    assert [s["id"] for s in streamed] == list(dataset.ids())
    for s in streamed:
        points, viewpoint = dataset.cloud(s["id"])
        np.testing.assert_array_equal(s["cloud"][0], points)
        np.testing.assert_array_equal(s["cloud"][1], viewpoint)
        np.testing.assert_array_equal(s["trajectory"], dataset.trajectory(s["id"]))
        np.testing.assert_array_equal(s["depth"], dataset.depth(s["id"]))
    assert [s["id"] for s in tar] == list(dataset.ids())
    # Python's own tarfile reads the members: the files layout's bytes.
    with tarfile.open(f"{packed}/packs/00001.tar") as pack:
        assert pack.getnames()[0] == "00000004.cloud.pcd"
        member = pack.extractfile("00000004.trajectory.csv").read()
    assert member == support.read_bytes(f"{support.SMOKE}/trajectories/00000/00000004.csv")


def test_stored_features_are_what_describe_gives_for_the_files(tmp_path):
    out = str(tmp_path / "described")
    support.cli("generate", support.SMOKE_SCENARIO, "--features", "agsf,vfh-contact+action", "--layout", "tar",
                "--out", out, "--jobs", "2")
    d = agpush.Dataset(out)
    X, y, ids = d.features("agsf")
    assert X.dtype == np.float32 and X.shape == (len(ids), 35)
    np.testing.assert_array_equal(ids, d.ids(valid_only=True))
    samples = d.samples()
    assert list(y) == [samples["label"][list(samples["id"]).index(i)] for i in ids]
    for k, sample_id in enumerate(ids[:3]):
        points, viewpoint = d.cloud(int(sample_id))
        values = agpush.describe(points, viewpoint, trajectory=d.trajectory(int(sample_id)), descriptors=["agsf"])["agsf"]
        # The binding rebuilds the camera pose from the viewpoint array: the
        # same values to float rounding (evaluate's are bit-equal, a C++ test).
        np.testing.assert_allclose(X[k], values, rtol=1e-5, atol=1e-6)
    # Without stored matrices the same rows are computed, bit for bit (the
    # smoke dataset is the same scenario in the files layout, no features).
    X2, y2, ids2 = agpush.Dataset(support.SMOKE).features("agsf")
    np.testing.assert_array_equal(X2, X)
    np.testing.assert_array_equal(ids2, ids)
    assert list(y2) == list(y)


def test_a_dataset_is_indexable_like_a_sequence(dataset):
    records = list(dataset)
    assert len(records) == len(dataset)
    for k in (0, 3, len(dataset) - 1):
        assert dataset[k]["id"] == records[k]["id"]
        assert dataset[k]["label"] == records[k]["label"]
        np.testing.assert_array_equal(dataset[k]["trajectory"], records[k]["trajectory"])
    assert dataset[-1]["id"] == records[-1]["id"]
    with pytest.raises(IndexError, match="out of range for a dataset of"):
        dataset[len(dataset)]
    with pytest.raises(TypeError, match="must be integers"):
        dataset["x"]

"""agpush.train, Model and load_model against `agpush train`, `predict` and `plan`."""
import numpy as np
import pytest

import agpush
import support

TRAIN = dict(trees=60, seed=3, threads=2)


@pytest.fixture(scope="module")
def model():
    return agpush.train(support.SMOKE, "agsf", **TRAIN)


@pytest.fixture(scope="module")
def dataset():
    return agpush.Dataset(support.SMOKE)


def g9(x):
    return "%.9g" % x


def test_a_trained_model_is_the_cli_s_byte_for_byte(model, tmp_path):
    model.save(str(tmp_path / "m.agmodel"))
    assert support.read_bytes(tmp_path / "m.agmodel") == support.read_bytes(support.SMOKE_MODEL)
    assert model.descriptor == "agsf" and model.target == "label" and model.samples > 0
    assert model.classes == agpush.Dataset(support.SMOKE).classes
    assert model.feature_names == agpush.feature_names("agsf")
    loaded = agpush.load_model(support.SMOKE_MODEL)
    assert loaded.classes == model.classes and loaded.objects == model.objects


def test_predictions_equal_agpush_predict(model, dataset):
    loaded = agpush.load_model(support.SMOKE_MODEL)
    for i in dataset.ids(valid_only=True)[:4]:
        name = f"00000/{i:08d}"
        rows = support.csv_rows(support.cli(
            "predict", "--model", support.SMOKE_MODEL, "--cloud", f"{support.SMOKE}/clouds/{name}.pcd",
            "--trajectory", f"{support.SMOKE}/trajectories/{name}.csv"))
        assert rows[0] == ["id", "predicted"] + [f"p_{c}" for c in model.classes]
        points, viewpoint = dataset.cloud(i)
        p = model.predict_proba(points, viewpoint, trajectory=dataset.trajectory(i))
        assert [g9(v) for v in p] == rows[1][2:]
        assert model.predict(points, viewpoint, trajectory=dataset.trajectory(i)) == rows[1][1]
        np.testing.assert_array_equal(loaded.predict_proba(points, viewpoint, trajectory=dataset.trajectory(i)), p)


def test_a_planned_push_equals_agpush_predict_push(model, dataset):
    i = dataset.ids(valid_only=True)[0]
    points, viewpoint = dataset.cloud(i)
    top = points[np.argmax(points[:, 2])]
    push = (float(top[0]), float(top[1]), float(top[2]), 0.0, 1.0)
    rows = support.csv_rows(support.cli(
        "predict", "--model", support.SMOKE_MODEL, "--cloud", f"{support.SMOKE}/clouds/00000/{i:08d}.pcd",
        "--push", ",".join(repr(v) for v in push)))
    assert [g9(v) for v in model.predict_proba(points, viewpoint, push=push)] == rows[1][2:]


def test_a_plan_equals_agpush_plan(model, dataset, tmp_path):
    i = dataset.ids(valid_only=True)[0]
    points, viewpoint = dataset.cloud(i)
    goal = model.classes[0]
    support.cli("plan", "--model", support.SMOKE_MODEL, "--cloud", f"{support.SMOKE}/clouds/00000/{i:08d}.pcd",
                "--goal", goal, "--candidates", "40", "--out", str(tmp_path))
    rows = support.csv_rows(open(tmp_path / "plan.csv").read())
    plan = model.plan(points, viewpoint, goal, candidates=40)
    assert len(plan) == len(rows) - 1 > 5
    header = rows[0]
    for got, row in zip(plan, rows[1:]):
        want = dict(zip(header, row))
        assert int(want["rank"]) == got["rank"] and int(want["index"]) == got["index"]
        assert [want[k] for k in ("contact_x", "contact_y", "contact_z")] == [g9(v) for v in got["contact"]]
        assert [want["dx"], want["dy"]] == [g9(v) for v in got["direction"]]
        assert want["predicted"] == got["predicted"]
        assert [want[f"p_{c}"] for c in model.classes] == [g9(v) for v in got["probabilities"]]
        assert got["p_goal"] == got["probabilities"][0]
    assert np.all(np.diff(plan["p_goal"]) <= 0)


def test_regression_models(dataset, tmp_path):
    m = agpush.train(support.SMOKE, "agsf", target="travel_m", trees=30, seed=1)
    assert m.target == "travel_m" and m.classes == []
    i = dataset.ids(valid_only=True)[0]
    points, viewpoint = dataset.cloud(i)
    value = m.predict(points, viewpoint, trajectory=dataset.trajectory(i))
    m.save(str(tmp_path / "r.agmodel"))
    rows = support.csv_rows(support.cli(
        "predict", "--model", str(tmp_path / "r.agmodel"), "--cloud", f"{support.SMOKE}/clouds/00000/{i:08d}.pcd",
        "--trajectory", f"{support.SMOKE}/trajectories/00000/{i:08d}.csv"))
    assert rows[1][1] == g9(value)
    with pytest.raises(ValueError, match="regression"):
        m.predict_proba(points, viewpoint, trajectory=dataset.trajectory(i))


def test_errors(model, dataset, tmp_path):
    i = dataset.ids(valid_only=True)[0]
    points, viewpoint = dataset.cloud(i)
    with pytest.raises(ValueError, match="unknown option 'tress'"):
        agpush.train(support.SMOKE, "agsf", tress=5)
    with pytest.raises(ValueError, match="'nope'"):
        agpush.train(support.SMOKE, "nope")
    with pytest.raises(TypeError, match="^trees: expected an integer, got str 'many'$"):
        agpush.train(support.SMOKE, "agsf", trees="many")
    with pytest.raises(ValueError, match=r"trees must be in \[1, 100000\], got 1000000"):
        agpush.train(support.SMOKE, "agsf", trees=10**6)
    with pytest.raises(ValueError, match=r"candidates must be in \[1, 100000\], got 1000000000"):
        model.plan(points, viewpoint, "topple", candidates=10**9)
    with pytest.raises(ValueError, match="not one of"):
        model.plan(points, viewpoint, "fly")
    with pytest.raises(OSError, match="no-such-dataset"):
        agpush.train(str(tmp_path / "no-such-dataset"), "agsf")
    (tmp_path / "bad.agmodel").write_text("not a model\n")
    with pytest.raises(OSError, match="bad.agmodel"):
        agpush.load_model(str(tmp_path / "bad.agmodel"))
    with pytest.raises(OSError):
        model.save(str(tmp_path / "missing-folder" / "m.agmodel"))


def test_a_batch_is_the_single_predictions_stacked(model, dataset):
    records = [r for r in dataset.iter_samples(valid_only=True)][:5]
    single = np.vstack([model.predict_proba(*r["cloud"], trajectory=r["trajectory"]) for r in records])
    batch = model.predict_proba(records)
    assert batch.shape == (5, len(model.classes))
    np.testing.assert_allclose(batch, single, rtol=0, atol=1e-12)
    labels = model.predict(records)
    assert labels.shape == (5,)
    assert list(labels) == [model.predict(*r["cloud"], trajectory=r["trajectory"]) for r in records]
    # A whole dataset: its valid, describable samples in id order.
    X, _, ids = dataset.features("agsf")
    assert model.predict_proba(dataset).shape == (len(ids), len(model.classes))


def test_feature_importances_need_a_model_trained_with_them(model):
    with pytest.raises(AttributeError, match="trained without importances"):
        model.feature_importances_
    m = agpush.train(support.SMOKE, "agsf", compute_importance=True, **TRAIN)
    imp = m.feature_importances_
    assert imp.shape == (len(m.feature_names),) and abs(float(imp.sum()) - 1) < 1e-5

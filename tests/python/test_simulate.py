"""agpush.simulate against the dataset `agpush generate` wrote for the same scenario."""
import threading

import numpy as np
import pytest

import agpush
import support


def files_of(sample, folder):
    """The sample's files as the writers make them, keyed like the dataset's folders."""
    out = {}
    if sample["cloud"] is not None:
        agpush.write_cloud(str(folder / "c.pcd"), *sample["cloud"])
        out["clouds"] = support.read_bytes(folder / "c.pcd")
    if sample["depth"] is not None:
        agpush.write_depth_png(str(folder / "d.png"), sample["depth"])
        out["depth"] = support.read_bytes(folder / "d.png")
    agpush.write_trajectory(str(folder / "t.csv"), sample["trajectory"])
    agpush.write_poses(str(folder / "p.csv"), sample["poses"])
    out["trajectories"] = support.read_bytes(folder / "t.csv")
    out["poses"] = support.read_bytes(folder / "p.csv")
    return out


def dataset_files(i):
    import os

    out = {}
    for kind, ext in [("clouds", "pcd"), ("depth", "png"), ("trajectories", "csv"), ("poses", "csv")]:
        path = f"{support.SMOKE}/{kind}/00000/{i:08d}.{ext}"
        if os.path.exists(path):
            out[kind] = support.read_bytes(path)
    return out


def test_every_sample_is_the_generated_one_byte_for_byte(tmp_path):
    simulator = agpush.Simulator(support.SMOKE_SCENARIO)
    rows = open(f"{support.SMOKE}/samples.csv").read().splitlines()[1:]
    assert simulator.count == len(rows) == 9 and simulator.seed == 7
    valid = 0
    for i in range(simulator.count):
        s = simulator.simulate(i)
        assert s["row"] == rows[i], i
        assert s["id"] == i
        valid += s["status"] == "valid"
        assert (s["reason"] == "") == (s["status"] == "valid")
        assert files_of(s, tmp_path) == dataset_files(i), i
    assert valid >= 6


def test_the_module_function_and_its_motion():
    s = agpush.simulate(support.SMOKE_SCENARIO, 0)
    fields = dict(zip(open(f"{support.SMOKE}/samples.csv").readline().strip().split(","), s["row"].split(",")))
    assert s["label"] == fields["label"]
    assert ["%.9g" % v for v in s["motion"]["displacement"]] == [fields["disp_x"], fields["disp_y"], fields["disp_z"]]
    assert "%.9g" % s["motion"]["travel_m"] == fields["travel_m"]
    points, viewpoint = s["cloud"]
    assert points.dtype == np.float32 and len(points) == int(fields["points"])
    # Another seed is another sample.
    assert agpush.simulate(support.SMOKE_SCENARIO, 0, seed=8)["row"] != s["row"]


def test_threads_simulate_and_describe_concurrently():
    simulator = agpush.Simulator(support.SMOKE_SCENARIO)
    serial = {i: simulator.simulate(i)["row"] for i in range(4)}
    points, viewpoint = agpush.read_cloud(support.MILK)
    trajectory = np.loadtxt(support.MILK_PUSH, delimiter=",", skiprows=1)
    reference = agpush.describe(points, viewpoint, trajectory=trajectory)["agosf-3"]
    results, errors = {}, []

    def simulate(ids):
        try:
            for i in ids:
                results[i] = simulator.simulate(i)["row"]
        except Exception as e:  # reported below; a thread's exception is otherwise lost
            errors.append(e)

    def describe():
        try:
            for _ in range(3):
                np.testing.assert_array_equal(agpush.describe(points, viewpoint, trajectory=trajectory)["agosf-3"],
                                              reference)
        except Exception as e:
            errors.append(e)

    threads = [threading.Thread(target=simulate, args=([0, 2],)), threading.Thread(target=simulate, args=([1, 3],)),
               threading.Thread(target=describe), threading.Thread(target=describe)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert errors == []
    assert results == serial


def test_errors(tmp_path):
    with pytest.raises(ValueError, match="outside scenario 'smoke' \\(9 samples\\)"):
        agpush.simulate(support.SMOKE_SCENARIO, 9)
    with pytest.raises(ValueError, match=r"^seed: '-1' is out of range \[0, 18446744073709551615\]$"):
        agpush.simulate(support.SMOKE_SCENARIO, 0, seed=-1)
    with pytest.raises(ValueError, match="out of range"):
        agpush.Simulator(support.SMOKE_SCENARIO, seed=2**64)
    with pytest.raises(TypeError, match="^seed: expected an integer, got float 1.5$"):
        agpush.simulate(support.SMOKE_SCENARIO, 0, seed=1.5)
    with pytest.raises(OSError, match="missing.yaml"):
        agpush.simulate(str(tmp_path / "missing.yaml"), 0)
    (tmp_path / "bad.yaml").write_text("name: x\nseed: 1\nnoise: {model: laser}\n")
    with pytest.raises(ValueError, match="bad.yaml"):
        agpush.Simulator(str(tmp_path / "bad.yaml"))

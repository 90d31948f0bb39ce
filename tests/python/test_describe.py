"""agpush.describe and friends against `agpush describe` on the real milk carton."""
import numpy as np
import pytest

import agpush
import support

DESCRIPTORS = ["agosf-3", "agvfh", "vfh-origin", "agsf", "pfh-contact+action", "omsegi-2", "grsd"]


def cli_describe(*args):
    rows = support.csv_rows(support.cli("describe", "--cloud", support.MILK, *args))
    return {r[0]: np.array([float(v) for v in r[1:] if v != ""], dtype=np.float32) for r in rows[1:]}


def milk():
    points, viewpoint = agpush.read_cloud(support.MILK)
    trajectory = np.loadtxt(support.MILK_PUSH, delimiter=",", skiprows=1)
    return points, viewpoint, trajectory


def test_descriptors_equal_the_cli_exactly():
    points, viewpoint, trajectory = milk()
    ours = agpush.describe(points, viewpoint, trajectory=trajectory, descriptors=DESCRIPTORS)
    theirs = cli_describe("--trajectory", support.MILK_PUSH, "--descriptors", ",".join(DESCRIPTORS))
    assert list(ours) == DESCRIPTORS
    for name in DESCRIPTORS:
        assert ours[name].dtype == np.float32
        # %.9g round-trips float32, so equal text means equal values.
        np.testing.assert_array_equal(ours[name], theirs[name], err_msg=name)


def test_an_explicit_contact_equals_the_cli():
    points, viewpoint, trajectory = milk()
    # A carton point 3 cm above where the fingertip comes closest.
    gaps = np.linalg.norm(points[:, None, :] - trajectory[None, :, 1:], axis=2)
    nearest = points[np.unravel_index(np.argmin(gaps), gaps.shape)[0]]
    contact = tuple(float(v) for v in points[np.argmin(np.linalg.norm(points - nearest - (0, 0, 0.03), axis=1))])
    ours = agpush.describe(points, viewpoint, contact=contact, trajectory=trajectory, descriptors=["agosf-2"])
    theirs = cli_describe("--trajectory", support.MILK_PUSH, "--contact", ",".join(repr(v) for v in contact),
                          "--descriptors", "agosf-2")
    np.testing.assert_array_equal(ours["agosf-2"], theirs["agosf-2"])
    # The contact moves the action frame: not the trajectory's own contact.
    plain = agpush.describe(points, viewpoint, trajectory=trajectory, descriptors=["agosf-2"])
    assert not np.array_equal(plain["agosf-2"], ours["agosf-2"])


def test_a_cloud_from_arrays_is_the_cloud_from_its_file():
    points, viewpoint, trajectory = milk()
    assert points.shape == (13704, 3) and points.dtype == np.float32
    header = open(support.MILK, "rb").read(400).split(b"\n")
    expected = [float(v) for line in header if line.startswith(b"VIEWPOINT") for v in line.split()[1:]]
    # The quaternion comes back from the rotation it stands for: q or -q.
    expected = np.array(expected, dtype=np.float32)
    np.testing.assert_array_equal(viewpoint[:3], expected[:3])
    np.testing.assert_allclose(viewpoint[3:] * np.sign(viewpoint[3] * expected[3]), expected[3:], atol=1e-6)
    # float64 input goes through float32 as a PCD file would.
    a = agpush.describe(points.astype(np.float64), list(viewpoint), trajectory=trajectory)
    b = agpush.describe(points, viewpoint, trajectory=trajectory)
    np.testing.assert_array_equal(a["agosf-3"], b["agosf-3"])


def test_names_equal_the_cli():
    for name in ["agosf-3", "agsf+action", "grsd"]:
        assert agpush.feature_names(name) == support.cli("describe", "--names", name).split()
    names = agpush.descriptor_names()
    assert len(names) == 10 + 3 * 8
    assert {"agosf-1", "agosf-8", "omsegi-3", "non-agosf-5", "vfh-contact", "action"} <= set(names)
    for n in names:
        assert len(agpush.feature_names(n)) > 0


@pytest.mark.parametrize("call, kind, message", [
    (lambda p, v, t: agpush.describe(p, v), ValueError, "give exactly one of trajectory"),
    (lambda p, v, t: agpush.describe(p, v, trajectory=t, push=(0, 0.6, 0.1, 0, 1)), ValueError, "exactly one of"),
    (lambda p, v, t: agpush.describe(p[:, :2], v, trajectory=t), ValueError, "got shape (13704, 2)"),
    (lambda p, v, t: agpush.describe(p, v[:6], trajectory=t), ValueError, "expected 7 numbers, got shape (6,)"),
    (lambda p, v, t: agpush.describe(p, v, trajectory=t[:1]), ValueError, "at least 2"),
    (lambda p, v, t: agpush.describe(p, v, trajectory=t, descriptors=["agosf-9"]), ValueError, "agosf-9"),
    (lambda p, v, t: agpush.describe(p, v, trajectory=t, descriptors=["nope"]), ValueError, "'nope'"),
    (lambda p, v, t: agpush.describe(p, v, push=(0, 0, 5, 0, 1)), ValueError, "max_explicit_contact_offset"),
    (lambda p, v, t: agpush.describe(np.full((20, 3), np.nan), v, trajectory=t), ValueError, "point 0 is not finite"),
    (lambda p, v, t: agpush.read_cloud("/nonexistent/x.pcd"), OSError, "/nonexistent/x.pcd"),
    (lambda p, v, t: agpush.describe(p, [np.nan] * 7, trajectory=t), ValueError,
     "viewpoint: VIEWPOINT nan nan nan nan nan nan nan is not finite (NaN or Inf)"),
    (lambda p, v, t: agpush.describe(p, [0, 0, 1, 0, 0, 0, 0], trajectory=t), ValueError,
     "the quaternion qw qx qy qz has norm 0; it must be a unit quaternion"),
    (lambda p, v, t: agpush.describe(p * 1e30, v, trajectory=t), ValueError, "lies beyond 10000 m"),
    (lambda p, v, t: agpush.describe(p.astype(np.complex128), v, trajectory=t), TypeError,
     "expected real numbers, got a complex array (dtype complex128)"),
])
def test_errors_carry_agpush_messages(call, kind, message):
    points, viewpoint, trajectory = milk()
    with pytest.raises(kind) as e:
        call(points, viewpoint, trajectory)
    assert message in str(e.value)

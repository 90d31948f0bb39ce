"""What the Python suites share: paths from ctest's environment and the CLI."""
import csv
import os
import subprocess

CLI = os.environ["AGPUSH_CLI"]
SOURCE = os.environ["AGPUSH_SOURCE_DIR"]
SHARED = os.environ["AGPUSH_SHARED_DATA"]
WORK = os.environ["AGPUSH_PYTEST_DIR"]
SMOKE_SCENARIO = os.path.join(SOURCE, "scenarios", "smoke.yaml")
SMOKE = os.path.join(WORK, "smoke")
SMOKE_MODEL = os.path.join(WORK, "smoke-agsf.agmodel")
# The model both the CLI and the binding train: small, so the suites stay fast.
TRAIN_ARGS = ["--descriptor", "agsf", "--trees", "60", "--seed", "3", "--no-cache", "--jobs", "2"]
MILK = os.path.join(SHARED, "kinect", "milk_world.pcd")
MILK_PUSH = os.path.join(SHARED, "kinect", "milk_push.csv")


def cli(*args):
    """Runs `agpush ARGS`, returning stdout; fails with stderr on a non-zero exit."""
    r = subprocess.run([CLI, *args], capture_output=True, text=True)
    assert r.returncode == 0, f"agpush {' '.join(args)} exited {r.returncode}: {r.stderr}"
    return r.stdout


def csv_rows(text):
    return list(csv.reader(text.splitlines()))


def read_bytes(path):
    with open(path, "rb") as f:
        return f.read()

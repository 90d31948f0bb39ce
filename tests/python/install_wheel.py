"""The `pip install` path without compiling again: the build tree's module is
installed (cmake --install, component python) where scikit-build collects it,
setup.py makes the wheel from that (--skip-cmake), and the wheel goes into a
fresh venv whose python imports agpush from outside the source tree: its
__version__ is the CLI's, and its catalogue and meshes are the copies inside
the installed package. Usage: install_wheel.py BUILD_DIR WORK_DIR"""
import glob
import os
import shutil
import subprocess
import sys
import sysconfig

import support


def run(*args, cwd=None, env=None):
    r = subprocess.run(args, cwd=cwd, env=env, capture_output=True, text=True)
    assert r.returncode == 0, f"{' '.join(args)} exited {r.returncode}:\n{r.stdout}\n{r.stderr}"
    return r.stdout


build, work = sys.argv[1], sys.argv[2]
shutil.rmtree(work, ignore_errors=True)
src = os.path.join(work, "src")
os.makedirs(os.path.join(src, "tools", "python"))
for f in ("setup.py", "pyproject.toml", "CMakeLists.txt"):
    shutil.copy(os.path.join(support.SOURCE, f), src)
shutil.copytree(os.path.join(support.SOURCE, "tools", "python", "agpush"), os.path.join(src, "tools", "python", "agpush"))

# scikit-build's folders for this python (skbuild.constants.SKBUILD_DIR).
plat = f"{sysconfig.get_platform()}-{sys.version_info[0]}.{sys.version_info[1]}"
skbuild = os.path.join(src, "_skbuild", plat)
stage = os.path.join(work, "stage")
run("cmake", "--install", build, "--component", "python", "--prefix", stage)
installed = glob.glob(os.path.join(stage, "lib", "python*", "dist-packages", "agpush"))
assert len(installed) == 1, installed
package = os.path.join(skbuild, "cmake-install", "tools", "python", "agpush")
shutil.copytree(installed[0], package)
os.makedirs(os.path.join(skbuild, "cmake-build"))
with open(os.path.join(skbuild, "cmake-build", "install_manifest.txt"), "w") as manifest:
    for root, _, files in os.walk(package):
        for f in sorted(files):
            manifest.write(os.path.join(root, f) + "\n")

dist = os.path.join(work, "dist")
run(sys.executable, "setup.py", "--skip-cmake", "bdist_wheel", "-d", dist, cwd=src)
wheels = glob.glob(os.path.join(dist, "agpush-*.whl"))
assert len(wheels) == 1, wheels

venv = os.path.join(work, "venv")
run(sys.executable, "-m", "venv", "--system-site-packages", venv)
run(os.path.join(venv, "bin", "pip"), "install", "--no-index", "--no-deps", "--no-build-isolation", wheels[0])

# Outside the tree, without PYTHONPATH: the venv's copy, and what it finds.
scenario = os.path.join(work, "no-catalogue.yaml")
with open(support.SMOKE_SCENARIO) as f:
    text = "".join(line for line in f if not line.startswith("catalogue:"))
with open(scenario, "w") as f:
    f.write(text)
env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
probe = (
    "import agpush, sys; "
    "print(agpush.__file__); print(agpush.__version__); print(agpush.assets_dir()); "
    "s = agpush.simulate(sys.argv[1], 0); print(s['row'].split(',')[0])"
)
out = run(os.path.join(venv, "bin", "python"), "-c", probe, scenario, cwd="/", env=env).splitlines()
site = os.path.realpath(venv)
assert os.path.realpath(out[0]).startswith(site), out[0]
cli_version = run(support.CLI, "--version").split()[1]
assert out[1] == cli_version, (out[1], cli_version)
assert os.path.realpath(out[2]).startswith(site) and os.path.isfile(os.path.join(out[2], "objects.yaml")), out[2]
assert os.path.isdir(os.path.join(out[2], "meshes")), out[2]
print("wheel", os.path.basename(wheels[0]), "installed and imported from", out[0])

"""`pip install .` for agpush's Python module, through scikit-build (Debian's
python3-skbuild): it configures the project's CMake without tests or
benchmarks, builds the module and installs it with the catalogues and meshes
(the `install-python` target, tools/python/CMakeLists.txt). With no Python
index reachable:

    python3 -m venv --system-site-packages V
    V/bin/pip install --no-build-isolation .
    V/bin/pip wheel --no-build-isolation .     # a wheel instead
"""
import re

from skbuild import setup


def project_version():
    # The one place the version is written: CMakeLists.txt's project().
    with open("CMakeLists.txt", encoding="utf-8") as f:
        return re.search(r"project\(agpush VERSION ([0-9.]+)", f.read()).group(1)


setup(
    name="agpush",
    version=project_version(),
    description="Physics-simulated push data generation and learning for object affordances",
    license="See the repository",
    packages=["agpush"],
    package_dir={"agpush": "tools/python/agpush"},
    python_requires=">=3.9",
    install_requires=["numpy"],
    cmake_args=[
        "-DCMAKE_BUILD_TYPE=Release",
        "-DAGPUSH_BUILD_TESTS=OFF",
        "-DAGPUSH_BUILD_BENCHMARKS=OFF",
        "-DAGPUSH_PYTHON_INSTALL_DIR=tools/python",
    ],
    cmake_install_target="install-python",
)

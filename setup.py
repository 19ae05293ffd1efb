"""The build step of `pip install .` (pyproject.toml): the CMake build of the extension
unthrottled._core (python/CMakeLists.txt, pybind11), copied into the wheel beside
python/unthrottled/*.py.

UNTHROTTLED_CMAKE_BUILD_DIR names an already-configured build tree (relative paths from this
folder): only `cmake --build DIR --target unthrottled_python` runs there (nothing to do when
it is up to date) and its _core is copied. Without it, a temporary tree is configured
(Release; no program, tests or benchmarks), built and removed.
"""
import os
import re
import shutil
import subprocess
import sys
import sysconfig
import tempfile

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))
GIVEN = os.environ.get("UNTHROTTLED_CMAKE_BUILD_DIR", "")
GIVEN_TREE = os.path.join(ROOT, GIVEN) if GIVEN else ""
if GIVEN_TREE and not os.path.exists(os.path.join(GIVEN_TREE, "CMakeCache.txt")):
    sys.exit(f"UNTHROTTLED_CMAKE_BUILD_DIR={GIVEN}: {GIVEN_TREE} is not a configured CMake "
             "build tree (no CMakeCache.txt)")


def project_version():
    with open(os.path.join(ROOT, "CMakeLists.txt")) as f:
        return re.search(r"project\(unthrottled VERSION ([0-9.]+)", f.read()).group(1)


def configure(tree):
    args = ["cmake", "-S", ROOT, "-B", tree, "-DCMAKE_BUILD_TYPE=Release",
            "-DUNTHROTTLED_BUILD_APP=OFF", "-DUNTHROTTLED_BUILD_TESTS=OFF",
            "-DUNTHROTTLED_BUILD_BENCH=OFF", "-DUNTHROTTLED_BUILD_PYTHON=ON",
            f"-DPYTHON_EXECUTABLE={sys.executable}"]
    if shutil.which("ccache"):
        args.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
    subprocess.run(args, check=True)


class CMakeBuild(build_ext):
    """Builds the CMake target unthrottled_python in the given or a temporary tree."""

    def build_extension(self, ext):
        tree = GIVEN_TREE or os.path.join(self.build_temp, "cmake")
        if not GIVEN_TREE:
            configure(tree)
        subprocess.run(["cmake", "--build", tree, "--target", "unthrottled_python",
                        f"-j{os.cpu_count() or 1}"], check=True)
        suffix = sysconfig.get_config_var("EXT_SUFFIX")
        built = os.path.join(tree, "python", "unthrottled", "_core" + suffix)
        if not os.path.exists(built):
            sys.exit(f"{built}: not found: the tree's module is not built for this Python "
                     f"({sys.executable}, {suffix})")
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(built, target)


# setuptools' own build folder: inside the given tree, else a temporary one removed after
# the build (never the source tree's build/, the CMake build's default place).
with tempfile.TemporaryDirectory(prefix="unthrottled-setuptools-") as scratch:
    base = os.path.join(GIVEN_TREE or scratch, "setuptools")
    os.makedirs(base, exist_ok=True)
    setup(version=project_version(),
          ext_modules=[Extension("unthrottled._core", sources=[])],
          cmdclass={"build_ext": CMakeBuild},
          options={"build": {"build_base": base}, "egg_info": {"egg_base": base}})

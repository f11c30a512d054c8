"""The build step of `pip install .` (pyproject.toml): CMake builds only the extension modopt._modopt
and the static modopt libraries it links, so the installed module needs no LD_LIBRARY_PATH.

Environment: MODOPT_CMAKE_BUILD_DIR (default build/pip) keeps the CMake tree between installs;
CMAKE_BUILD_PARALLEL_LEVEL and CMAKE_CXX_COMPILER_LAUNCHER (e.g. ccache) are CMake's own.
"""
import os
import pathlib
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent


def project_version():
    """The version of project(modopt VERSION x.y.z) in CMakeLists.txt: one place for both builds."""
    match = re.search(r"project\(modopt\s+VERSION\s+([0-9.]+)", (ROOT / "CMakeLists.txt").read_text())
    if not match:
        sys.exit("setup.py: no 'project(modopt VERSION ...)' in CMakeLists.txt")
    return match.group(1)


class CMakeBuild(build_ext):
    """Configures the project for this interpreter, builds the target modopt_python, copies the module."""

    def build_extension(self, ext):
        if shutil.which("cmake") is None:
            sys.exit("setup.py: cmake not found; install it (Debian: scripts/setup.sh --minimal)")
        build_dir = pathlib.Path(os.environ.get("MODOPT_CMAKE_BUILD_DIR", ROOT / "build" / "pip")).resolve()
        subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build_dir), "-DCMAKE_BUILD_TYPE=Release",
                        f"-DPython3_EXECUTABLE={sys.executable}", "-DMODOPT_BUILD_PYTHON=ON",
                        "-DMODOPT_BUILD_TESTS=OFF", "-DMODOPT_BUILD_BENCHMARKS=OFF", "-DMODOPT_MPI=OFF"],
                       check=True)
        command = ["cmake", "--build", str(build_dir), "--target", "modopt_python"]
        if "CMAKE_BUILD_PARALLEL_LEVEL" not in os.environ:
            command += ["-j", str(os.cpu_count() or 1)]
        subprocess.run(command, check=True)
        built = sorted((build_dir / "python" / "modopt").glob("_modopt*.so"))
        if len(built) != 1:
            sys.exit(f"setup.py: expected one _modopt*.so in {build_dir / 'python' / 'modopt'}, found {len(built)}")
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[0], target)


setup(version=project_version(), ext_modules=[Extension("modopt._modopt", sources=[])],
      cmdclass={"build_ext": CMakeBuild})

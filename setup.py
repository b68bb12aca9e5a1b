"""Builds the Python module with the project's CMake build (docs/python.md): configures
build/ when it is not configured yet (VMSIM_BUILD_DIR names another directory), builds the
vmsim and vmsim_python targets and packages python/vmsim with the compiled vmsim/_core."""

import glob
import os
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build_dir = os.path.abspath(os.environ.get("VMSIM_BUILD_DIR", os.path.join(ROOT, "build")))
        if not os.path.exists(os.path.join(build_dir, "CMakeCache.txt")):
            subprocess.check_call(["cmake", "-S", ROOT, "-B", build_dir, "-DCMAKE_BUILD_TYPE=Release",
                                   "-DVMSIM_BUILD_TESTS=OFF", f"-DVMSIM_PYTHON_EXECUTABLE={sys.executable}"])
        jobs = str(os.cpu_count() or 1)
        # the CLI too: both take the version of this build
        subprocess.check_call(["cmake", "--build", build_dir, "--target", "vmsim", "vmsim_python", "-j", jobs])
        built = glob.glob(os.path.join(build_dir, "python", "vmsim", "_core*.so"))
        if len(built) != 1:
            raise RuntimeError(f"the CMake build left {len(built)} vmsim/_core modules in {build_dir}")
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(built[0], target)


setup(
    packages=["vmsim"],
    package_dir={"vmsim": "python/vmsim"},
    ext_modules=[Extension("vmsim._core", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": os.path.join("build", "setuptools")}},
)

"""`pip install --no-build-isolation .` from a checkout: the package `ominus`
(python/ominus/) and its compiled module, built by CMake for the interpreter
that runs pip, with ominus's libraries linked into it (docs/python.md)."""

import glob
import os
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

SOURCE = os.path.dirname(os.path.abspath(__file__))


def version():
    # The one place the version is kept: project(ominus VERSION ...) in CMakeLists.txt.
    with open(os.path.join(SOURCE, "CMakeLists.txt")) as f:
        return re.search(r"project\(ominus VERSION ([0-9.]+)", f.read()).group(1)


class CMakeModule(Extension):
    def __init__(self):
        super().__init__("ominus._ominus", sources=[])


class BuildWithCMake(build_ext):
    def build_extension(self, ext):
        build = os.path.abspath(os.path.join(self.build_temp, "cmake"))
        configure = ["cmake", "-S", SOURCE, "-B", build, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
                     # Static libraries inside the module: nothing else to install or to find at run time.
                     "-DOMINUS_SHARED_LIBS=OFF", "-DCMAKE_POSITION_INDEPENDENT_CODE=ON",
                     "-DOMINUS_BUILD_TESTS=OFF", "-DOMINUS_BUILD_BENCHMARKS=OFF", "-DOMINUS_WITH_PEERS=OFF",
                     "-DOMINUS_INSTALL=OFF", "-DOMINUS_BUILD_PYTHON=ON", f"-DPython3_EXECUTABLE={sys.executable}"]
        subprocess.run(configure, check=True)
        subprocess.run(["cmake", "--build", build, "--target", "ominus_python"], check=True)
        built = glob.glob(os.path.join(build, "python", "ominus", "_ominus*.so"))
        if len(built) != 1:
            raise RuntimeError(f"the build made {built}, not one module")
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copy(built[0], target)


setup(version=version(), packages=["ominus"], package_dir={"": "python"}, ext_modules=[CMakeModule()],
      cmdclass={"build_ext": BuildWithCMake})

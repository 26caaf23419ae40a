"""Builds topogrid._core with the repository's CMake build (TOPOGRID_BUILD_PYTHON=ON).

The extension links the C++ host port (port/host) and the core, so it is built by the same
CMakeLists.txt as the command line rather than by a second list of sources here.
"""

import os
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def project_version() -> str:
    """project(topogrid VERSION X.Y.Z ...) of the top CMakeLists.txt: the one source of the version."""
    with open(os.path.join(ROOT, "CMakeLists.txt"), encoding="utf-8") as f:
        found = re.search(r"project\(\s*topogrid\s+VERSION\s+([0-9]+\.[0-9]+\.[0-9]+)", f.read())
    if not found:
        raise RuntimeError("no project(topogrid VERSION X.Y.Z) in " + os.path.join(ROOT, "CMakeLists.txt"))
    return found.group(1)



class CMakeBuild(build_ext):
    def build_extension(self, ext: Extension) -> None:
        build_dir = os.path.abspath(os.path.join(self.build_temp, "cmake"))
        subprocess.check_call(
            [
                "cmake",
                "-S", ROOT,
                "-B", build_dir,
                "-DCMAKE_BUILD_TYPE=Release",
                "-DTOPOGRID_BUILD_PYTHON=ON",
                "-DTOPOGRID_BUILD_TESTS=OFF",
                "-DTOPOGRID_BUILD_EXAMPLES=OFF",
                "-DTOPOGRID_INSTALL=OFF",
                f"-DPython_EXECUTABLE={sys.executable}",
            ]
        )
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", "2")
        subprocess.check_call(["cmake", "--build", build_dir, "--target", "topogrid_python_core", "-j", jobs])
        built = os.path.join(build_dir, "python", "topogrid", os.path.basename(self.get_ext_filename(ext.name)))
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(built, target)


setup(
    version=project_version(),
    ext_modules=[Extension("topogrid._core", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
)

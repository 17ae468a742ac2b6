"""Point the CMake exports of the PyPI ROS wheels at this venv's Python and numpy headers.

The wheels are built in a manylinux container, and the generated ``*__rosidl_generator_pyExport.cmake``
files keep that container's include paths (``/opt/python/cp311-cp311/...``). CMake refuses imported
targets with non-existent include directories, so a message package that depends on ``std_msgs``
fails to configure. This rewrites those two paths once after installation; run by ``./fwuav``.
"""
from __future__ import annotations

import sys
import sysconfig
from pathlib import Path

import numpy

BUILD_PYTHON_INCLUDE = "/opt/python/cp311-cp311/include/python3.11"
BUILD_NUMPY_INCLUDE = "/opt/python/cp311-cp311/lib/python3.11/site-packages/numpy/_core/include"


def main(prefix: str) -> int:
    replacements = {
        BUILD_PYTHON_INCLUDE: sysconfig.get_paths()["include"],
        BUILD_NUMPY_INCLUDE: numpy.get_include(),
    }
    changed = 0
    for path in Path(prefix, "share").glob("*/cmake/*.cmake"):
        text = path.read_text()
        new = text
        for old, repl in replacements.items():
            new = new.replace(old, repl)
        if new != text:
            path.write_text(new)
            changed += 1
    print(f"fwuav: rewrote wheel build paths in {changed} CMake export files", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))

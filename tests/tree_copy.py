"""What the slot tests share (tests/test_new_law.py, tests/test_new_allocator.py): a copy of the
C++ tree, the count of what a change touched, and the build of a small program against the copy.

The build compiles only the core library of the copied tree (a unity build, Release) and the
program, nothing else of the project; with ccache, CCACHE_BASEDIR makes the copies' paths no
obstacle to the cache.
"""

from __future__ import annotations

import filecmp
import os
import pathlib
import shutil
import subprocess

ROOT = pathlib.Path(__file__).resolve().parent.parent


def copy_tree(dest: pathlib.Path) -> None:
    """The C++ tree as CMake builds it: cpp/, cmake/ and the top CMakeLists.txt."""
    shutil.copytree(ROOT / "cpp", dest / "cpp")
    shutil.copytree(ROOT / "cmake", dest / "cmake")
    shutil.copy2(ROOT / "CMakeLists.txt", dest / "CMakeLists.txt")


def changes(before: pathlib.Path, after: pathlib.Path) -> tuple[list[str], list[str], int]:
    """New files, edited files and the number of changed lines in the edited ones."""
    new, edited, lines = [], [], 0
    for path in sorted(after.rglob("*")):
        if not path.is_file():
            continue
        rel = path.relative_to(after)
        old = before / rel
        if not old.exists():
            new.append(str(rel))
        elif not filecmp.cmp(old, path, shallow=False):
            edited.append(str(rel))
            a, b = old.read_text().splitlines(), path.read_text().splitlines()
            lines += len(set(b) - set(a)) + len(set(a) - set(b))
    return new, edited, lines


def build_toy(tmp_path: pathlib.Path, tree: pathlib.Path, files: dict[str, str]) -> pathlib.Path:
    """Configures and builds the project in ``files`` ({name: text}, its CMakeLists.txt among
    them; SHIPBS_TREE, SHIPBS_TESTS and SHIPBS_BENCH are set to the copied tree, tests/cpp and
    bench/) and returns the build folder. Asserts that both steps succeed."""
    toy = tmp_path / "toy"
    toy.mkdir()
    for name, text in files.items():
        (toy / name).write_text(text)
    build = tmp_path / "build"
    configure = ["cmake", "-S", str(toy), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release"]
    configure += [f"-DSHIPBS_TREE={tree}", f"-DSHIPBS_TESTS={ROOT / 'tests/cpp'}", f"-DSHIPBS_BENCH={ROOT / 'bench'}"]
    configure += ["-DSHIPBS_UNITY_BUILD=ON"]  # a build from scratch: about 25 % less time
    if shutil.which("ninja"):
        configure += ["-G", "Ninja"]
    if shutil.which("ccache"):
        configure += ["-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"]
    env = dict(os.environ, CCACHE_BASEDIR=str(tmp_path))  # the copies' paths do not defeat the cache
    configured = subprocess.run(configure, capture_output=True, text=True, env=env)
    assert configured.returncode == 0, configured.stdout[-3000:] + configured.stderr[-3000:]
    jobs = os.environ.get("SHIPBS_TEST_JOBS", "2")
    built = subprocess.run(
        ["nice", "cmake", "--build", str(build), "-j", jobs], capture_output=True, text=True, env=env
    )
    assert built.returncode == 0, built.stdout[-4000:] + built.stderr[-4000:]
    return build

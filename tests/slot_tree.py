"""Shared by the slot tests (tests/test_new_law.py, tests/test_new_estimator.py,
tests/test_new_allocator.py, tests/test_new_sensor_channel.py): a copy of the C++ tree, the
count of what a new component changed in it, its registration line and a build of the core
library with the shared C++ tests and a toy's own check against that copy.

Only the core library (a unity build, Release) and one doctest program are built, nothing else
of the project; with ccache, CCACHE_BASEDIR makes the copies' paths no obstacle.
"""

from __future__ import annotations

import filecmp
import os
import pathlib
import shutil
import subprocess
from typing import Callable

ROOT = pathlib.Path(__file__).resolve().parent.parent

# The program: the shared C++ tests named in `tests` (their files in tests/cpp) and the toy's
# toy_check.cpp, on the copy's core library.
TOY_CMAKE = """\
cmake_minimum_required(VERSION 3.18)
project(toy LANGUAGES CXX)
add_subdirectory(${SHIPBS_TREE} shipbs)
find_package(doctest REQUIRED)
list(TRANSFORM SHIPBS_TEST_FILES PREPEND ${SHIPBS_TESTS}/)
add_executable(toy ${SHIPBS_TEST_FILES} property_cases.cpp toy_check.cpp)
target_include_directories(toy PRIVATE ${SHIPBS_TESTS} ${SHIPBS_BENCH})
target_link_libraries(toy PRIVATE shipbs::core doctest::doctest)
"""


def copy_tree(dest: pathlib.Path) -> None:
    """What a C++ build of the core needs: cpp/, cmake/ and the top CMakeLists.txt."""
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


def toy_tree(
    tmp_path: pathlib.Path, add: Callable[[pathlib.Path], None], what: str
) -> tuple[pathlib.Path, list[str], list[str], int]:
    """Copies the tree twice, lets `add` write a toy into the second copy as a maintainer would
    and returns that copy with what changed against the first: (tree, new, edited, lines)."""
    original, tree = tmp_path / "original", tmp_path / "tree"
    copy_tree(original)
    copy_tree(tree)
    add(tree)
    new, edited, lines = changes(original, tree)
    print(f"toy {what}: {len(new)} new files {new}, {len(edited)} edited file {edited}, {lines} changed line")
    return tree, new, edited, lines


def register(registry: pathlib.Path, marker: str, line: str) -> None:
    """Inserts `line` above the registry's last comment (the one that contains `marker`)."""
    lines = registry.read_text().splitlines(keepends=True)
    last = next(i for i, text in enumerate(lines) if marker in text)
    lines.insert(last, line)
    registry.write_text("".join(lines))


def build_and_run_toy(
    tmp_path: pathlib.Path, tree: pathlib.Path, test_files: list[str], toy_check: str
) -> subprocess.CompletedProcess[str]:
    """Builds the copy's core with tests/cpp/<test_files> and `toy_check` (a doctest file) into
    one program, runs it (asserting it passed) and returns the run; its list of test cases is
    the program `tmp_path/build/toy` with --list-test-cases."""
    toy = tmp_path / "toy"
    toy.mkdir()
    (toy / "CMakeLists.txt").write_text(TOY_CMAKE)
    (toy / "toy_check.cpp").write_text(toy_check)
    (toy / "property_cases.cpp").write_text("namespace shipbs::test {\nlong g_property_cases = 0;\n}\n")
    build = tmp_path / "build"
    configure = ["cmake", "-S", str(toy), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release"]
    configure += [f"-DSHIPBS_TREE={tree}", f"-DSHIPBS_TESTS={ROOT / 'tests/cpp'}", f"-DSHIPBS_BENCH={ROOT / 'bench'}"]
    configure += [f"-DSHIPBS_TEST_FILES={';'.join(test_files)}"]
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
    ran = subprocess.run([str(build / "toy")], capture_output=True, text=True)
    assert ran.returncode == 0, ran.stdout[-4000:] + ran.stderr[-2000:]
    assert "0 failed" in ran.stdout and "test cases:" in ran.stdout
    return ran


def listed_test_cases(tmp_path: pathlib.Path) -> str:
    """The names of the test cases of the program build_and_run_toy built."""
    program = tmp_path / "build/toy"
    return subprocess.run([str(program), "--list-test-cases"], capture_output=True, text=True).stdout

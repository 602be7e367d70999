"""The README's Python example runs exactly as written, from the build tree and after
`cmake --install` to a prefix, and the default install directory is on Debian python3's path."""
import os
import pathlib
import re
import subprocess
import sys

import pytest

from conftest import BUILD_DIR, SOURCE_DIR


def readme_example():
    text = (SOURCE_DIR / "README.md").read_text()
    section = text.split("\n## Python\n", 1)[1].split("\n## ", 1)[0]
    blocks = re.findall(r"```python\n(.*?)```", section, re.S)
    assert blocks, "README.md has no Python example in its Python section"
    return blocks[0]


def run_example(tmp_path, pythonpath):
    script = tmp_path / "example.py"
    script.write_text(readme_example())
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(pythonpath)
    p = subprocess.run(["/usr/bin/python3", str(script)], cwd=tmp_path, env=env, capture_output=True, text=True,
                       timeout=180)
    assert p.returncode == 0, p.stdout + p.stderr
    assert p.stdout.splitlines()[-1] == "io 3"
    return p


def test_readme_example_in_the_build_tree(tmp_path):
    run_example(tmp_path, BUILD_DIR / "python")


def _cache(name):
    for line in (BUILD_DIR / "CMakeCache.txt").read_text().splitlines():
        if line.startswith(name + ":"):
            return line.split("=", 1)[1]
    return None


def test_readme_example_after_cmake_install(tmp_path):
    prefix = tmp_path / "prefix"
    p = subprocess.run(["cmake", "--install", str(BUILD_DIR), "--prefix", str(prefix)], capture_output=True,
                       text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    site = prefix / f"lib/python{sys.version_info.major}.{sys.version_info.minor}/dist-packages"
    assert (site / "periodmatrix" / "__init__.py").exists()
    work = tmp_path / "run"
    work.mkdir()
    out = run_example(work, site)
    # the installed copy was imported, not the build tree's
    q = subprocess.run(["/usr/bin/python3", "-c", "import periodmatrix; print(periodmatrix.__file__)"], cwd=work,
                       env={**os.environ, "PYTHONPATH": str(site)}, capture_output=True, text=True)
    assert q.stdout.strip().startswith(str(site)), q.stdout + q.stderr


def test_default_install_directory_is_on_the_path():
    prefix, rel = _cache("CMAKE_INSTALL_PREFIX"), _cache("PM_PYTHON_INSTALL_DIR")
    if prefix not in ("/usr/local", "/usr"):
        pytest.skip(f"configured with prefix {prefix}")
    path = subprocess.run(["/usr/bin/python3", "-c", "import sys; print('\\n'.join(sys.path))"], env={},
                          capture_output=True, text=True).stdout.split()
    assert os.path.join(prefix, rel) in path

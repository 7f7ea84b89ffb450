"""The wheel (docs/embedding.md#wheel): ``scripts/wheel`` builds it for manylinux2014, every shared library in it
needs glibc 2.17 at most, and it installs into a fresh virtual environment with no Rust toolchain on PATH, where
``tyrekit demo``, ``tyrekit capi-path`` and ``tyrekit fmu`` run. About 20 s once cargo's zig build in target/ and
scripts/wheel's tools (target/wheel-env) are there and pip's cache is warm; 2 to 3 minutes the first time (zig links
every crate anew). No older distribution is at hand to install it on: the glibc symbol versions stand for one."""

from __future__ import annotations

import re
import shutil
import subprocess
import zipfile
from pathlib import Path
from typing import Dict, Tuple

from conftest import MF61, ROOT, clean_env, fresh_venv, pip_install

OLDEST_GLIBC = (2, 17)
"""manylinux2014's glibc: the newest a library in the wheel may need."""
LEGACY_MANYLINUX = {"manylinux1": (2, 5), "manylinux2010": (2, 12), "manylinux2014": (2, 17)}


def tag_glibc(platform: str) -> Tuple[int, int]:
    """The glibc of a manylinux platform tag ("manylinux2014_x86_64", "manylinux_2_17_x86_64")."""
    numbered = re.match(r"manylinux_(\d+)_(\d+)_", platform)
    if numbered:
        return int(numbered[1]), int(numbered[2])
    legacy = platform.split("_", 1)[0]
    assert legacy in LEGACY_MANYLINUX, f"{platform} is no manylinux tag"
    return LEGACY_MANYLINUX[legacy]


def glibc_needed(library: Path) -> Tuple[int, ...]:
    """The newest ``GLIBC_`` symbol version a shared library needs, from its dynamic symbols (``objdump -T``)."""
    assert shutil.which("objdump"), "objdump (binutils) reads the libraries' glibc symbol versions"
    symbols = subprocess.run(["objdump", "-T", str(library)], capture_output=True, text=True, check=True).stdout
    return max(tuple(map(int, v.split("."))) for v in re.findall(r"\bGLIBC_(\d+(?:\.\d+)+)", symbols))


def without_rust(env: Dict[str, str]) -> Dict[str, str]:
    """``env`` whose PATH has no directory with cargo, rustc or rustup in it."""
    dirs = [d for d in env["PATH"].split(":") if not any((Path(d) / t).exists() for t in ("cargo", "rustc", "rustup"))]
    return {**env, "PATH": ":".join(dirs)}


def test_the_wheel_is_manylinux2014_and_runs_without_the_source_tree_or_rust(tmp_path: Path) -> None:
    wheels = tmp_path / "wheels"
    built = subprocess.run(
        ["bash", str(ROOT / "scripts" / "wheel"), str(wheels)], capture_output=True, text=True, timeout=900
    )
    assert built.returncode == 0, built.stdout + built.stderr
    assert not (ROOT / "python" / "tyrekit" / "native").exists(), "the build backend removes what it staged"
    [wheel] = wheels.glob("tyrekit-*-cp39-abi3-*.whl")

    platforms = wheel.name[: -len(".whl")].split("-")[-1].split(".")
    assert platforms and all(tag_glibc(p) <= OLDEST_GLIBC for p in platforms), wheel.name
    unpacked = tmp_path / "unpacked"
    with zipfile.ZipFile(wheel) as archive:
        archive.extractall(unpacked)
    libraries = sorted(p.relative_to(unpacked).as_posix() for p in unpacked.rglob("*.so"))
    assert libraries == [
        "tyrekit/_core.abi3.so",
        "tyrekit/native/lib/libtyrekit.so",
        "tyrekit/native/lib/libtyrekit_fmu.so",
    ]
    for library in libraries:
        assert glibc_needed(unpacked / library) <= OLDEST_GLIBC, library
    assert (unpacked / "tyrekit" / "native" / "include" / "tyrekit.h").is_file()

    venv = tmp_path / "venv"
    bin_dir = fresh_venv(venv)
    env = without_rust(clean_env())
    assert shutil.which("cargo", path=env["PATH"]) is None
    pip_install(bin_dir, f"{wheel}[plot]", env=env)

    def tyrekit(*args: str) -> subprocess.CompletedProcess:
        return subprocess.run(
            [str(bin_dir / "tyrekit"), *args], capture_output=True, text=True, timeout=300, cwd=tmp_path, env=env
        )

    demo = tyrekit("demo", "-o", str(tmp_path))
    assert demo.returncode == 0, demo.stderr
    assert Path(demo.stdout.strip()).is_file() and Path(demo.stdout.strip()).parent == tmp_path
    site = subprocess.run(
        [str(bin_dir / "python"), "-c", "import tyrekit; print(tyrekit.__file__)"],
        capture_output=True,
        text=True,
        timeout=60,
        cwd=tmp_path,
        env=env,
    )
    assert Path(site.stdout.strip()).is_relative_to(venv), "the installed package, not the source tree"
    lib = Path(tyrekit("capi-path", "--lib").stdout.strip())
    include = Path(tyrekit("capi-path", "--include").stdout.strip())
    assert lib.is_relative_to(venv) and (lib / "libtyrekit.so").is_file() and (include / "tyrekit.h").is_file()
    fmu = tyrekit("fmu", str(MF61), "-o", str(tmp_path / "tyre.fmu"))
    assert fmu.returncode == 0 and (tmp_path / "tyre.fmu").is_file(), fmu.stderr


def test_scripts_wheel_installs_the_build_requirement_of_pyproject() -> None:
    """scripts/wheel builds without pip's isolation, with maturin as [build-system] requires pins it."""
    pyproject = (ROOT / "pyproject.toml").read_text(encoding="utf-8")
    [requires] = re.findall(r'^\[build-system\]\nrequires = \["([^"]+)"\]$', pyproject, re.MULTILINE)
    assert f'install -q "{requires}"' in (ROOT / "scripts" / "wheel").read_text(encoding="utf-8")

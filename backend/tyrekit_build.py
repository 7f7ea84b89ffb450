"""tyrekit's build backend (PEP 517, pyproject.toml's ``[build-system]``): maturin's, with the C library, its header
and the FMU's model library in every install (docs/embedding.md#wheel).

maturin builds the extension module (crates/tyrekit-py) only; the C API (crates/tyrekit-capi) and the FMU's model
library (crates/tyrekit-fmu) are other crates' shared libraries. So, before maturin builds a wheel, this backend
builds both with cargo and stages them with ``tyrekit.h`` in ``python/tyrekit/native/``, which maturin packs with
the package (``[tool.maturin] include``); the staged copies are removed afterwards. An editable install builds them
where ``tyrekit.native`` finds them in a source checkout, the cargo build's own directory. An sdist carries the
whole workspace (maturin's keeps only the crates the extension depends on).

maturin's own arguments (``--config-settings maturin.build-args="..."`` or ``MATURIN_PEP517_ARGS``) choose the
build of the libraries too: with ``--zig --compatibility manylinux2014`` they are linked by cargo-zigbuild against
glibc 2.17, as maturin links the extension, so that the wheel's tag holds for every library in it; ``--target`` is
passed on to cargo.
"""

from __future__ import annotations

import argparse
import io
import json
import os
import re
import shlex
import shutil
import subprocess
import sys
import tarfile
from contextlib import contextmanager
from pathlib import Path
from typing import Any, Dict, Iterator, List, Mapping, NamedTuple, NoReturn, Optional

import maturin

ROOT = Path(__file__).resolve().parents[1]
"""The project: pyproject.toml and the cargo workspace."""
CRATES = {"tyrekit-capi": "tyrekit", "tyrekit-fmu": "tyrekit_fmu"}
"""The crates of the shared libraries, and the name of each one's library."""
HEADER = ROOT / "crates" / "tyrekit-capi" / "include" / "tyrekit.h"
NATIVE = ROOT / "python" / "tyrekit" / "native"
"""Where the header and the libraries are staged for a wheel (git ignores the directory)."""
SHARED_SUFFIXES = (".so", ".dylib", ".dll")
MANYLINUX_GLIBC = {"manylinux1": "2.5", "manylinux2010": "2.12", "manylinux2014": "2.17"}
"""The glibc of each legacy manylinux tag; ``manylinux_2_N`` says its own."""
ZIG_REQUIRES = ["ziglang>=0.17,<0.18", "cargo-zigbuild>=0.24,<0.25"]
"""What a ``--zig`` build needs besides maturin: zig links the libraries for an older glibc, cargo-zigbuild runs
cargo with zig as the linker. Pinned to the minor releases the manylinux2014 wheel was tested with."""

ConfigSettings = Optional[Mapping[str, Any]]


class Build(NamedTuple):
    """How maturin's arguments ask for the libraries to be built."""

    zig: bool
    """Linked by zig (``--zig``)."""
    glibc: Optional[str]
    """The glibc to link against ("2.17"), for a manylinux tag (``--compatibility``); None for this machine's."""
    target: Optional[str]
    """The Rust target (``--target``); None for the host."""


def build_of(config_settings: ConfigSettings) -> Build:
    """The build maturin's arguments ask for.

    Parameters
    ----------
    config_settings : mapping or None
        The PEP 517 config settings: maturin reads its arguments from ``maturin.build-args`` (or
        ``MATURIN_PEP517_ARGS``).

    Returns
    -------
    Build
        Zig or not, the glibc and the target.
    """
    parser = argparse.ArgumentParser(add_help=False, allow_abbrev=False)
    parser.add_argument("--zig", action="store_true")
    parser.add_argument("--compatibility", "--manylinux", action="append", default=[])
    parser.add_argument("--target")
    known, _ = parser.parse_known_args(maturin.get_maturin_pep517_args(config_settings))
    manylinux = [tag for tag in known.compatibility if glibc_of(tag) is not None]
    if len(manylinux) > 1:
        fail(f"one manylinux tag at a time, not {manylinux}")
    glibc = glibc_of(manylinux[0]) if manylinux else None
    if glibc is not None and not known.zig:
        fail(
            f"a manylinux wheel ({manylinux[0]}) needs the C and FMU libraries linked against glibc {glibc} too: "
            "add --zig to maturin's arguments (docs/embedding.md#wheel)"
        )
    if known.zig and glibc is None:
        fail("--zig links for an older glibc: name it, e.g. --compatibility manylinux2014")
    return Build(known.zig, glibc, known.target)


def glibc_of(compatibility: str) -> Optional[str]:
    """The glibc of a maturin ``--compatibility`` value.

    Parameters
    ----------
    compatibility : str
        "manylinux2014", "manylinux_2_28", "linux", "off", ...

    Returns
    -------
    str or None
        "2.17", "2.28", ...; None for a tag that is not manylinux ("linux", "off", "pypi").
    """
    if compatibility in MANYLINUX_GLIBC:
        return MANYLINUX_GLIBC[compatibility]
    numbered = re.fullmatch(r"manylinux_(\d+)_(\d+)", compatibility)
    if numbered:
        return f"{numbered[1]}.{numbered[2]}"
    if compatibility.startswith("musllinux"):
        fail(f"{compatibility}: the C and FMU libraries are built for glibc only (a manylinux tag)")
    return None


def fail(message: str) -> NoReturn:
    """Stop the build with a message (pip shows it), as maturin's hooks do.

    Parameters
    ----------
    message : str
        What is wrong and what to do.

    Raises
    ------
    SystemExit
        Always.
    """
    raise SystemExit(f"tyrekit's build backend: {message}")


def build_libraries(build: Build) -> Dict[str, Path]:
    """Build the C library and the FMU's model library with cargo (release), as ``build`` says.

    Parameters
    ----------
    build : Build
        Zig or not, the glibc and the target.

    Returns
    -------
    dict
        The path of each shared library cargo built, by library name ("tyrekit", "tyrekit_fmu").
    """
    command: List[str] = ["cargo", "build"]
    target = build.target
    if build.zig:
        command = [cargo_zigbuild(), "zigbuild"]
        target = f"{target or host_target()}.{build.glibc}"
    command += ["--release", "--message-format=json-render-diagnostics"]
    for crate in CRATES:
        command += ["-p", crate]
    if target is not None:
        command += ["--target", target]
    print(f"Running `{shlex.join(command)}`", flush=True)
    built = subprocess.run(command, cwd=ROOT, stdout=subprocess.PIPE, text=True)
    if built.returncode != 0:
        fail(f"`{shlex.join(command)}` failed (exit status {built.returncode}); its messages are above")
    libraries = {}
    for line in built.stdout.splitlines():
        message = json.loads(line)
        if message.get("reason") == "compiler-artifact" and message["target"]["name"] in CRATES.values():
            for filename in message["filenames"]:
                if Path(filename).suffix in SHARED_SUFFIXES:
                    libraries[message["target"]["name"]] = Path(filename)
    missing = set(CRATES.values()) - set(libraries)
    if missing:
        fail(f"`{shlex.join(command)}` built no shared library {sorted(missing)}")
    return libraries


def cargo_zigbuild() -> str:
    """The cargo-zigbuild executable of this build's environment.

    Returns
    -------
    str
        Its path: on PATH (pip's isolated build environment puts its scripts there) or beside this python.
    """
    found = shutil.which("cargo-zigbuild") or shutil.which("cargo-zigbuild", path=str(Path(sys.executable).parent))
    if found is None:
        fail(
            "a --zig build needs cargo-zigbuild and ziglang (the backend asks pip for them); without build "
            f"isolation, install them first: python -m pip install {' '.join(shlex.quote(r) for r in ZIG_REQUIRES)}"
        )
    return str(found)


def host_target() -> str:
    """The Rust target of this machine (``rustc -vV``'s host), which a zig build suffixes with the glibc.

    Returns
    -------
    str
        E.g. "x86_64-unknown-linux-gnu".
    """
    version = subprocess.run(["rustc", "-vV"], capture_output=True, text=True, check=True).stdout
    host = re.search(r"^host: (\S+)$", version, re.MULTILINE)
    if host is None or not host[1].endswith("-linux-gnu"):
        fail(f"a --zig build links against an older glibc: it needs a linux-gnu host or --target, not\n{version}")
    return host[1]


@contextmanager
def staged(libraries: Mapping[str, Path]) -> Iterator[None]:
    """The header and the libraries in ``python/tyrekit/native/`` for the time of a wheel's build.

    Parameters
    ----------
    libraries : mapping
        The shared libraries to stage (:func:`build_libraries`).

    Yields
    ------
    None
        While they are there; they are removed after, so that a source checkout never finds stale copies.
    """
    if NATIVE.exists():  # left by a build that was killed
        shutil.rmtree(NATIVE)
    try:
        (NATIVE / "include").mkdir(parents=True)
        (NATIVE / "lib").mkdir()
        shutil.copy2(HEADER, NATIVE / "include")
        for path in libraries.values():
            shutil.copy2(path, NATIVE / "lib")
        yield
    finally:
        shutil.rmtree(NATIVE)


def whole_workspace(sdist: Path) -> None:
    """Put the project's own Cargo.toml back into an sdist of maturin's, which lists only the workspace members
    that the extension depends on: the backend builds the C and FMU crates too (``[tool.maturin] include`` adds
    their files).

    Parameters
    ----------
    sdist : pathlib.Path
        The ``.tar.gz`` maturin wrote; rewritten in place.
    """
    manifest = (ROOT / "Cargo.toml").read_bytes()
    members = []
    with tarfile.open(sdist, "r:gz") as tar:
        for info in tar.getmembers():
            file = tar.extractfile(info) if info.isfile() else None
            members.append((info, file.read() if file is not None else None))
    [top] = {info.name.split("/")[0] for info, _ in members}
    with tarfile.open(sdist, "w:gz", format=tarfile.PAX_FORMAT) as tar:
        for info, data in members:
            if info.name == f"{top}/Cargo.toml":
                data = manifest
                info.size = len(manifest)
            tar.addfile(info, io.BytesIO(data) if data is not None else None)


def build_wheel(
    wheel_directory: str, config_settings: ConfigSettings = None, metadata_directory: Optional[str] = None
) -> str:
    """PEP 517: a wheel with the extension, the C library, its header and the FMU's model library.

    Parameters
    ----------
    wheel_directory : str
        Where to write it.
    config_settings : mapping or None
        maturin's arguments (``maturin.build-args``), which choose the libraries' build too (:func:`build_of`).
    metadata_directory : str or None
        The metadata of :func:`prepare_metadata_for_build_wheel`, if it ran.

    Returns
    -------
    str
        The wheel's file name.
    """
    build = build_of(config_settings)
    if build.zig:
        # cargo-zigbuild and maturin run zig as `python -m ziglang`: with this python, which has the ziglang of the
        # build's requirements (the hooks run in a process of their own).
        os.environ["CARGO_ZIGBUILD_PYTHON_PATH"] = sys.executable
    with staged(build_libraries(build)):
        name: str = maturin.build_wheel(wheel_directory, config_settings, metadata_directory)
    return name


def build_editable(
    wheel_directory: str, config_settings: ConfigSettings = None, metadata_directory: Optional[str] = None
) -> str:
    """PEP 517: an editable install; the C and FMU libraries are built in the checkout, where ``tyrekit.native``
    finds them (``target/release``, ``cargo build`` updates them after an edit).

    Parameters
    ----------
    wheel_directory : str
        Where to write the editable wheel.
    config_settings : mapping or None
        maturin's arguments (``maturin.build-args``); an editable install is built for this machine.
    metadata_directory : str or None
        The metadata of :func:`prepare_metadata_for_build_editable`, if it ran.

    Returns
    -------
    str
        The wheel's file name.
    """
    build = build_of(config_settings)
    if build != Build(zig=False, glibc=None, target=None):
        fail("an editable install is built for this machine, where it runs: leave out --zig, --compatibility, --target")
    build_libraries(build)
    name: str = maturin.build_editable(wheel_directory, config_settings, metadata_directory)
    return name


def build_sdist(sdist_directory: str, config_settings: ConfigSettings = None) -> str:
    """PEP 517: maturin's sdist with the whole workspace.

    Parameters
    ----------
    sdist_directory : str
        Where to write it.
    config_settings : mapping or None
        Passed to maturin.

    Returns
    -------
    str
        The sdist's file name.
    """
    name: str = maturin.build_sdist(sdist_directory, config_settings)
    whole_workspace(Path(sdist_directory) / name)
    return name


def get_requires_for_build_wheel(config_settings: ConfigSettings = None) -> List[str]:
    """PEP 517: what a wheel's build needs besides ``[build-system] requires``: maturin's, and zig's for ``--zig``.

    Parameters
    ----------
    config_settings : mapping or None
        maturin's arguments (``maturin.build-args``).

    Returns
    -------
    list of str
        Requirements.
    """
    requires: List[str] = maturin.get_requires_for_build_wheel(config_settings)
    return requires + (ZIG_REQUIRES if build_of(config_settings).zig else [])


get_requires_for_build_editable = maturin.get_requires_for_build_editable
get_requires_for_build_sdist = maturin.get_requires_for_build_sdist
prepare_metadata_for_build_wheel = maturin.prepare_metadata_for_build_wheel
prepare_metadata_for_build_editable = maturin.prepare_metadata_for_build_editable

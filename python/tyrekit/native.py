"""Where the compiled C libraries are: the C API (``tyrekit.h``, ``libtyrekit``) and the FMU's model library
(``libtyrekit_fmu``); docs/embedding.md#libraries.

An installed package carries them in ``tyrekit/native/include`` and ``tyrekit/native/lib`` (the build backend,
backend/tyrekit_build.py, puts them in every wheel, whether pip builds it from source or ``scripts/wheel`` does). A
package imported from a source checkout (an editable install) uses the cargo build's, ``crates/tyrekit-capi/include``
and ``target/release`` (``$CARGO_TARGET_DIR/release`` where that is set), which the editable install builds and
:data:`BUILD_COMMAND` rebuilds after an edit.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path
from typing import NamedTuple, Optional

PACKAGE = Path(__file__).resolve().parent
BUILD_COMMAND = "cargo build --release -p tyrekit-capi -p tyrekit-fmu"
"""Builds both libraries in a source checkout."""
LIBRARY_FILES = {"linux": "lib{}.so", "darwin": "lib{}.dylib", "win32": "{}.dll"}
"""The file name of a shared library, by ``sys.platform``."""


class NativeDirs(NamedTuple):
    """The directories of the C header and of the libraries."""

    include: Path
    lib: Path


def source_checkout() -> Optional[Path]:
    """The source checkout the package is imported from, if it is.

    Returns
    -------
    pathlib.Path or None
        The checkout (``python/tyrekit`` in it is this package, and it has the C API's crate); None for an installed
        package.
    """
    root = PACKAGE.parents[1]
    return root if (root / "crates" / "tyrekit-capi" / "Cargo.toml").is_file() else None


def native_dirs() -> NativeDirs:
    """Where the C header and the libraries are.

    Returns
    -------
    NativeDirs
        The cargo build's directories in a source checkout, else the installed package's ``tyrekit/native``.
    """
    checkout = source_checkout()
    if checkout is None:
        return NativeDirs(PACKAGE / "native" / "include", PACKAGE / "native" / "lib")
    target = Path(os.environ.get("CARGO_TARGET_DIR") or checkout / "target")
    return NativeDirs(checkout / "crates" / "tyrekit-capi" / "include", target / "release")


def library(stem: str) -> Path:
    """A shared library of this platform.

    Parameters
    ----------
    stem : str
        "tyrekit" (the C library) or "tyrekit_fmu" (the FMU's model library).

    Returns
    -------
    pathlib.Path
        Its path.

    Raises
    ------
    FileNotFoundError
        Naming the path and what builds it, if it is not there.
    OSError
        On a platform without a compiled library.
    """
    pattern = LIBRARY_FILES.get(sys.platform)
    if pattern is None:
        raise OSError(f"no compiled tyrekit library for platform {sys.platform!r}")
    path = native_dirs().lib / pattern.format(stem)
    if path.is_file():
        return path
    checkout = source_checkout()
    if checkout is not None:
        raise FileNotFoundError(f"{path} does not exist: build it with `{BUILD_COMMAND}` in {checkout}")
    raise FileNotFoundError(
        f"{path} does not exist: this tyrekit was installed without its C and FMU libraries (a wheel built by "
        "maturin alone?); reinstall it with `python -m pip install .` in a source checkout, or from the wheel of "
        "`bash scripts/wheel` (docs/embedding.md#wheel)"
    )

"""Where ``tyrekit.native`` finds the C header and libraries (docs/embedding.md#libraries): an installed package in
its own ``tyrekit/native``, a package imported from a source checkout in the cargo build's directories (a stale
staged copy in the checkout is never taken), and a missing library names what builds it."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from tyrekit import native
from tyrekit.native import NativeDirs


def test_an_installed_package_uses_its_own_directories(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    package = tmp_path / "lib" / "python3.11" / "site-packages" / "tyrekit"
    package.mkdir(parents=True)
    monkeypatch.setattr(native, "PACKAGE", package)
    assert native.source_checkout() is None
    assert native.native_dirs() == NativeDirs(package / "native" / "include", package / "native" / "lib")
    with pytest.raises(FileNotFoundError, match="installed without its C and FMU libraries.*pip install"):
        native.library("tyrekit_fmu")


@pytest.fixture
def checkout(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """A source checkout the package is imported from, with a stale staged copy of the libraries in it."""
    (tmp_path / "crates" / "tyrekit-capi").mkdir(parents=True)
    (tmp_path / "crates" / "tyrekit-capi" / "Cargo.toml").touch()
    package = tmp_path / "python" / "tyrekit"
    (package / "native" / "lib").mkdir(parents=True)
    (package / "native" / "lib" / native.LIBRARY_FILES["linux"].format("tyrekit")).touch()
    monkeypatch.setattr(native, "PACKAGE", package)
    monkeypatch.delenv("CARGO_TARGET_DIR", raising=False)
    return tmp_path


def test_a_checkout_uses_the_cargo_build(checkout: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    assert native.source_checkout() == checkout
    assert native.native_dirs() == NativeDirs(
        checkout / "crates" / "tyrekit-capi" / "include", checkout / "target" / "release"
    )
    with pytest.raises(FileNotFoundError, match=re.escape(f"build it with `{native.BUILD_COMMAND}` in {checkout}")):
        native.library("tyrekit")
    monkeypatch.setenv("CARGO_TARGET_DIR", str(checkout / "elsewhere"))
    assert native.native_dirs().lib == checkout / "elsewhere" / "release"

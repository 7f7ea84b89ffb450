"""Every public function and method of the package has a numpydoc docstring that documents all its parameters
and what it returns (numpydoc's validator: GL08 no docstring, PR01 a parameter not documented, PR02 a documented
parameter that does not exist, RT01 no Returns section).

Public: the functions and methods, not starting with an underscore, defined in a module of the package that does
not start with one (the compiled ``_core`` is checked by tests/test_stub.py) and is not one of the deprecated
re-exports. Classes document their fields as attribute docstrings (pdoc shows them), so only their methods are
checked; properties are documented by their first line.
"""

from __future__ import annotations

import importlib
import inspect
from typing import Any, Iterator, List, Tuple

import pytest

import tyrekit
from test_imports import MODULES

validate = pytest.importorskip("numpydoc.validate")

CHECKS = ("GL08", "PR01", "PR02", "RT01")
OPTIONAL = ("matplotlib", "scipy", "h5py")


def public_modules() -> List[str]:
    return sorted(
        name for name in MODULES if name != "tyrekit.__main__" and not any(p.startswith("_") for p in name.split("."))
    )


def functions(module: Any) -> Iterator[Tuple[str, Any]]:
    """(dotted name, object) of the public functions and methods defined in ``module``."""
    for name, obj in vars(module).items():
        if name.startswith("_") or getattr(obj, "__module__", None) != module.__name__:
            continue
        if inspect.isfunction(obj):
            yield f"{module.__name__}.{name}", obj
        elif inspect.isclass(obj):
            for attr, member in vars(obj).items():
                if attr.startswith("_"):
                    continue
                if isinstance(member, (staticmethod, classmethod)):
                    member = member.__func__
                if inspect.isfunction(member):
                    yield f"{module.__name__}.{name}.{attr}", member


def test_there_are_public_functions_to_check() -> None:
    found = [n for m in public_modules() for n, _ in functions(importlib.import_module(m))]
    assert len(found) > 150 and "tyrekit.tyre.Tyre.steady_state" in found


@pytest.mark.parametrize("module", public_modules())
def test_every_public_function_documents_its_parameters_and_returns(module: str) -> None:
    try:
        loaded = importlib.import_module(module)
    except ImportError as e:
        if any(d in str(e) for d in OPTIONAL):
            pytest.skip(str(e))
        raise
    problems = []
    for name, obj in functions(loaded):
        report = validate.validate(f"{obj.__module__}.{obj.__qualname__}")
        for code, message in report["errors"]:
            if code in CHECKS and not (code == "RT01" and _returns_none(obj)):
                problems.append(f"{name}: {code} {message}")
    assert not problems, "\n".join(problems)


def _returns_none(obj: Any) -> bool:
    return inspect.signature(obj).return_annotation in (None, "None")


def test_the_package_docstring_names_the_axes_and_units() -> None:
    assert "ISO-W" in (tyrekit.__doc__ or "") and "SI" in (tyrekit.__doc__ or "")

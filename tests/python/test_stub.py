"""The committed type stubs python/vfo_py/_core/*.pyi are the ones the built extension gives."""

from __future__ import annotations

import importlib.util
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]


def _generator():
    spec = importlib.util.spec_from_file_location("generate_stub", REPO / "tools" / "generate_stub.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_committed_core_stub_equals_the_generated_one():
    generator = _generator()
    generated, committed = generator.render(), generator.committed()
    assert sorted(generated) == sorted(committed), "regenerate: python tools/generate_stub.py"
    for name, text in generated.items():
        assert text.splitlines() == committed[name].splitlines(), f"{name}: regenerate: python tools/generate_stub.py"


def test_stub_spells_out_the_generated_keyword_constructors():
    stub = _generator().STUB.read_text(encoding="utf-8")
    assert "def __init__(self, *, k1: float = ..., kp: float = ..., epsilon: float = ...) -> None:" in stub
    assert "class StationGuardParams:" in stub

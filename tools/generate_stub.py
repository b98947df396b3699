"""Writes python/vfo_py/_core.pyi from the built extension (run after changing a binding).

pybind11-stubgen writes the stub; the keyword constructors of the parameter structs, which the
bindings implement with **kwargs, are then spelled out field by field so editors show them.
tests/python/test_stub.py fails when the committed stub differs from what this writes.
Usage: python tools/generate_stub.py [--check]
"""

from __future__ import annotations

import re
import subprocess
import sys
import tempfile
from pathlib import Path

STUB = Path(__file__).resolve().parents[1] / "python" / "vfo_py" / "_core.pyi"


def spell_out_constructors(text: str) -> str:
    out = []
    for block in re.split(r"(?m)^(?=class )", text):
        fields = re.search(r"_fields: typing\.ClassVar\[tuple\] = \(([^)]*)\)", block)
        if fields:
            names = re.findall(r"'(\w+)'", fields.group(1))
            args = []
            for name in names:
                kind = re.search(rf"def {name}\(self\) -> ([^:]+):", block)
                args.append(f"{name}: {kind.group(1).strip() if kind else 'typing.Any'} = ...")
            signature = "def __init__(self, *, " + ", ".join(args) + ") -> None:" if args else "def __init__(self) -> None:"
            block = block.replace("def __init__(self, **kwargs) -> None:", signature)
        out.append(block)
    return "".join(out)


def render() -> str:
    """The stub of the vfo_py._core that this interpreter imports."""
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run([sys.executable, "-m", "pybind11_stubgen", "vfo_py._core", "-o", tmp], check=True,
                       stdout=subprocess.DEVNULL)
        text = (Path(tmp) / "vfo_py" / "_core.pyi").read_text(encoding="utf-8")
    return spell_out_constructors(text)


def main(argv: list[str]) -> int:
    text = render()
    if "--check" in argv:
        if STUB.read_text(encoding="utf-8") != text:
            print(f"{STUB} is out of date: run python tools/generate_stub.py", file=sys.stderr)
            return 1
        return 0
    STUB.write_text(text, encoding="utf-8")
    print(f"wrote {STUB}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

"""Writes the type stubs of vfo_py._core (python/vfo_py/_core/__init__.pyi and one file per submodule,
e.g. _vision.pyi) from the built extension (run after changing a binding).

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

STUB_DIR = Path(__file__).resolve().parents[1] / "python" / "vfo_py" / "_core"
STUB = STUB_DIR / "__init__.pyi"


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


def render() -> dict[str, str]:
    """The stub files (name → text) of the vfo_py._core that this interpreter imports."""
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run([sys.executable, "-m", "pybind11_stubgen", "vfo_py._core", "-o", tmp], check=True,
                       stdout=subprocess.DEVNULL)
        out = Path(tmp) / "vfo_py" / "_core"
        return {f.name: spell_out_constructors(f.read_text(encoding="utf-8")) for f in sorted(out.glob("*.pyi"))}


def committed() -> dict[str, str]:
    """The stub files in the tree."""
    return {f.name: f.read_text(encoding="utf-8") for f in sorted(STUB_DIR.glob("*.pyi"))}


def main(argv: list[str]) -> int:
    files = render()
    if "--check" in argv:
        if committed() != files:
            print(f"{STUB_DIR} is out of date: run python tools/generate_stub.py", file=sys.stderr)
            return 1
        return 0
    STUB_DIR.mkdir(exist_ok=True)
    for old in STUB_DIR.glob("*.pyi"):
        if old.name not in files:
            old.unlink()
    for name, text in files.items():
        (STUB_DIR / name).write_text(text, encoding="utf-8")
    print(f"wrote {', '.join(files)} in {STUB_DIR}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

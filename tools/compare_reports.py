"""Compares every number of two Markdown reports to 3 significant digits, e.g. `make demo`'s
results/report.md before and after a numerics change (the report's figures must agree to 3
digits). Lines are matched by their key: a table row by its text cells, any other line by its text
with the numbers taken out; numbers are compared in order.

    python tools/compare_reports.py OLD.md NEW.md

Prints each line pair that differs, the lines only one report has, and a count; exit 1 if a
number differs.
"""

from __future__ import annotations

import math
import re
import sys

NUMBER = re.compile(r"[-−+]?\d+(?:\.\d+)?(?:e[-+]?\d+)?")


def numbers(line: str) -> list[float]:
    return [float(x.replace("−", "-")) for x in NUMBER.findall(line)]


def key(line: str) -> str:
    if line.startswith("|"):
        cells = [c.strip() for c in line.strip("|").split("|")]
        return "|".join(c for c in cells if c and not NUMBER.match(c) and c != "lost")
    return NUMBER.sub("#", line)


def same_to_3_digits(a: float, b: float) -> bool:
    if a == b:
        return True
    scale = max(abs(a), abs(b))
    return abs(a - b) <= 0.5 * 10 ** (math.floor(math.log10(scale)) - 2)


def lines_by_key(path: str) -> dict[str, list[str]]:
    out: dict[str, list[str]] = {}
    with open(path, encoding="utf-8") as fh:
        for line in fh.read().splitlines():
            out.setdefault(key(line), []).append(line)
    return out


def main(argv: list[str]) -> int:
    if len(argv) != 2:
        print(__doc__.strip().splitlines()[-4].strip(), file=sys.stderr)
        return 2
    old, new = lines_by_key(argv[0]), lines_by_key(argv[1])
    compared = differing = 0
    for k, lines in old.items():
        if k not in new:
            print("only in", argv[0] + ":", lines[0][:150])
            continue
        for a, b in zip(lines, new[k]):
            na, nb = numbers(a), numbers(b)
            pairs = list(zip(na, nb))
            bad = [(x, y) for x, y in pairs if not same_to_3_digits(x, y)]
            compared += len(pairs)
            differing += len(bad)
            if bad:
                print(f"- {a[:150]}\n+ {b[:150]}\n  differing: {bad[:8]}")
    for k, lines in new.items():
        if k not in old:
            print("only in", argv[1] + ":", lines[0][:150])
    print(f"numbers compared: {compared}, differing beyond 3 significant digits: {differing}")
    return 1 if differing else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

"""Per-module mutation score of the last `mutmut run`: `make mutation` prints it.

Reads mutmut's result files (mutants/<module>.py.meta, mutmut 3.8) and prints, per
mutated module, killed / total and the mutants not killed by status; then
`mutmut show <name>` shows one. Exit 1 when there are no results.
"""

from __future__ import annotations

import json
import sys
from collections import Counter
from pathlib import Path

# mutmut 3.8's exit codes (mutmut.stats.status_by_exit_code); any other is "suspicious"
STATUS = {
    1: "killed",
    3: "killed",
    0: "survived",
    5: "no tests",
    33: "no tests",
    None: "not checked",
    34: "skipped",
    36: "timeout",
    -24: "timeout",
    24: "timeout",
    152: "timeout",
    255: "timeout",
}


def main(mutants: Path = Path("mutants")) -> int:
    metas = sorted(mutants.rglob("*.py.meta"))
    if not metas:
        print(f"no mutmut results under {mutants}/: run `make mutation`", file=sys.stderr)
        return 1
    killed_all = total_all = 0
    for meta in metas:
        exit_codes = json.loads(meta.read_text())["exit_code_by_key"]
        statuses = Counter(STATUS.get(code, "suspicious") for code in exit_codes.values())
        killed, total = statuses.pop("killed", 0), len(exit_codes)
        killed_all, total_all = killed_all + killed, total_all + total
        others = ", ".join(f"{n} {status}" for status, n in sorted(statuses.items()))
        module = meta.relative_to(mutants).with_suffix("")
        others = f"; {others}" if others else ""
        print(f"{module}: {killed} / {total} killed ({killed / total:.1%}){others}")
    print(f"total: {killed_all} / {total_all} killed ({killed_all / total_all:.1%})")
    return 0


if __name__ == "__main__":
    sys.exit(main(*map(Path, sys.argv[1:])))

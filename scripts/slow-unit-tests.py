#!/usr/bin/env python3
"""Prints, one ctest regular expression a line, the unit tests that took longer than SECONDS in a
build's last ctest run (its Testing/Temporary/CTestCostData.txt): the list in tests/sanitized-skip.txt,
which scripts/test-sanitized.sh leaves out under the sanitizers.

    python3 scripts/slow-unit-tests.py build 0.3 > tests/sanitized-skip.txt

The command-line tests (cli_*, docs_commands) are not listed: test-sanitized.sh names its own."""
import re
import sys


def main() -> int:
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    build, limit = sys.argv[1], float(sys.argv[2])
    rows = []
    with open(f"{build}/Testing/Temporary/CTestCostData.txt") as f:
        for line in f:
            if line.startswith("---"):
                break  # the failed tests follow
            m = re.match(r"(.*) (\d+) ([\d.eE+-]+)$", line.rstrip("\n"))
            if not m:
                continue
            # A parameterised test's name goes on with "  # GetParam() = " and bytes that differ from
            # build to build: its expression ends before them.
            full = m.group(1)
            name = full.split("  #")[0].strip()
            if name.startswith(("cli_", "docs_")):
                continue
            # Parameters without a name generator are printed as their bytes or addresses, which differ
            # from build to build too: such a test is matched by its name before them (all its cases).
            if re.search(r"/.*(byte object|0x[0-9a-f]+)", name):
                rows.append((float(m.group(3)), name[: name.index("/", name.index(".")) + 1], None))
                continue
            rows.append((float(m.group(3)), name, "  #" in full))
    print(f"# Unit tests over {limit:g} s in a Release ctest run (scripts/slow-unit-tests.py): they plan,")
    print("# verify or simulate whole parts, several times longer under the sanitizers, and run code the")
    print("# faster tests also run there. One ctest regular expression a line; scripts/test-sanitized.sh")
    print("# leaves them out.")
    # No groups: ctest's regular expressions allow only ten in all, and the lines are joined by "|".
    printed = set()
    for seconds, name, parameterised in sorted(rows, key=lambda r: r[1]):
        line = f"^{re.escape(name)}" + ("" if parameterised is None else "  #" if parameterised else "$")
        if seconds > limit and line not in printed:
            printed.add(line)
            print(line)
    return 0


if __name__ == "__main__":
    sys.exit(main())

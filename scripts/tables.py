#!/usr/bin/env python3
"""Fills the README's result tables from what the tests measured.

    scripts/tables.py DIR            check the README against DIR's records
    scripts/tables.py DIR --write    rewrite the README's tables from them

DIR holds one file per measured value, written by the tests (Rust: the
`measured` crate; pytest: conftest's `record`) when DRIVEBY_MEASURED names
it; docs/bench-records holds the benchmarks' (scripts/bench.sh). docs/tables.toml lists the tables: each row's cells may name records as
{key}. A table stands in the README between `<!-- table:NAME -->` and
`<!-- /table:NAME -->`; a figure in the prose between `<!-- value:KEY -->` and
`<!-- /value -->`. A missing record, or a README that differs from what the
records give, is an error: a figure that is not regenerated goes stale.
"""
import difflib
import os
import re
import sys
import tomllib

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
KEY = re.compile(r"\{([A-Za-z0-9_.-]+)\}")
VALUE = re.compile(r"<!-- value:([A-Za-z0-9_.-]+) -->(.*?)<!-- /value -->", re.S)


def render(table, records, missing):
    def fill(cell):
        def one(m):
            if m.group(1) not in records:
                missing.add(m.group(1))
                return "?"
            return records[m.group(1)]

        return KEY.sub(one, cell)

    lines = ["| " + " | ".join(table["header"]) + " |", "|" + "---|" * len(table["header"])]
    for row in table["rows"]:
        if len(row) != len(table["header"]):
            sys.exit(f"docs/tables.toml: table {table['name']}: row {row[0]!r} has {len(row)} cells")
        lines.append("| " + " | ".join(fill(c) for c in row) + " |")
    return "\n".join(lines)


def main():
    if len(sys.argv) not in (2, 3) or (len(sys.argv) == 3 and sys.argv[2] != "--write"):
        sys.exit(__doc__.strip().splitlines()[2].strip())
    folder, write = sys.argv[1], len(sys.argv) == 3
    records = {}
    # The benchmarks' figures (scripts/bench.sh writes them with
    # docs/benchmarks.md), beside the tests'.
    bench = os.path.join(TOP, "docs", "bench-records")
    for base in (bench, folder):
        if not os.path.isdir(base):
            continue
        for name in os.listdir(base):
            with open(os.path.join(base, name)) as f:
                records[name] = f.read().strip()
    with open(os.path.join(TOP, "docs", "tables.toml"), "rb") as f:
        tables = tomllib.load(f)["table"]
    readme_path = os.path.join(TOP, "README.md")
    with open(readme_path) as f:
        readme = f.read()
    missing = set()
    new = readme
    for table in tables:
        begin, end = f"<!-- table:{table['name']} -->", f"<!-- /table:{table['name']} -->"
        if new.count(begin) != 1 or new.count(end) != 1:
            sys.exit(f"README.md: table {table['name']} needs one {begin} and one {end}")
        head, rest = new.split(begin)
        _, tail = rest.split(end)
        new = head + begin + "\n" + render(table, records, missing) + "\n" + end + tail
    def value(m):
        if m.group(1) not in records:
            missing.add(m.group(1))
            return m.group(0)
        return f"<!-- value:{m.group(1)} -->{records[m.group(1)]}<!-- /value -->"

    new = VALUE.sub(value, new)
    if missing:
        sys.exit(f"tables: no record of {', '.join(sorted(missing))} in {folder} (did its test run?)")
    if new == readme:
        print(f"tables: README's {len(tables)} tables and {len(VALUE.findall(new))} figures match the {len(records)} records")
        return
    if write:
        with open(readme_path, "w") as f:
            f.write(new)
        print("tables: README rewritten")
        return
    sys.stdout.writelines(difflib.unified_diff(readme.splitlines(True), new.splitlines(True), "README.md", "measured"))
    sys.exit("tables: README's result tables differ from what the tests measured "
             "(scripts/tables.py DIR --write after ./scripts/test.sh takes the new numbers)")


if __name__ == "__main__":
    main()

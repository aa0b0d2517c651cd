#!/usr/bin/env python3
"""Fills the result tables and figures of the README and the manual (docs/*.md)
from what the tests measured.

    scripts/tables.py DIR            check the pages against DIR's records
    scripts/tables.py DIR --write    rewrite their tables and figures from them

DIR holds one file per measured value, written by the tests (Rust: the
`measured` crate; pytest: conftest's `record`) when DRIVEBY_MEASURED names
it; docs/bench-records holds the benchmarks' (scripts/bench.sh). docs/tables.toml lists the tables: each row's cells may name records as
{key}. A table stands in one page between `<!-- table:NAME -->` and
`<!-- /table:NAME -->`; a figure in the prose between `<!-- value:KEY -->` and
`<!-- /value -->`, on any page. A missing record, a table on no page or on
two, or a page that differs from what the records give, is an error: a figure
that is not regenerated goes stale.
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
    docs = os.path.join(TOP, "docs")
    paths = [os.path.join(TOP, "README.md")] + sorted(
        os.path.join(docs, n) for n in os.listdir(docs) if n.endswith(".md"))
    pages = {}
    for path in paths:
        with open(path) as f:
            pages[path] = f.read()
    missing = set()
    new = dict(pages)
    for table in tables:
        begin, end = f"<!-- table:{table['name']} -->", f"<!-- /table:{table['name']} -->"
        where = [p for p, text in new.items() if begin in text or end in text]
        if len(where) != 1 or new[where[0]].count(begin) != 1 or new[where[0]].count(end) != 1:
            sys.exit(f"table {table['name']} needs one {begin} and one {end} on one page "
                     f"(found on {', '.join(map(rel, where)) or 'none'})")
        head, rest = new[where[0]].split(begin)
        _, tail = rest.split(end)
        new[where[0]] = head + begin + "\n" + render(table, records, missing) + "\n" + end + tail

    def value(m):
        if m.group(1) not in records:
            missing.add(m.group(1))
            return m.group(0)
        return f"<!-- value:{m.group(1)} -->{records[m.group(1)]}<!-- /value -->"

    new = {p: VALUE.sub(value, text) for p, text in new.items()}
    if missing:
        sys.exit(f"tables: no record of {', '.join(sorted(missing))} in {folder} (did its test run?)")
    changed = [p for p in paths if new[p] != pages[p]]
    figures = sum(len(VALUE.findall(t)) for t in new.values())
    if not changed:
        print(f"tables: {len(tables)} tables and {figures} figures on {len(paths)} pages "
              f"match the {len(records)} records")
        return
    if write:
        for p in changed:
            with open(p, "w") as f:
                f.write(new[p])
        print(f"tables: rewrote {', '.join(map(rel, changed))}")
        return
    for p in changed:
        sys.stdout.writelines(difflib.unified_diff(
            pages[p].splitlines(True), new[p].splitlines(True), rel(p), "measured"))
    sys.exit("tables: result tables differ from what the tests measured "
             "(scripts/tables.py DIR --write after ./scripts/test.sh takes the new numbers)")


def rel(path):
    return os.path.relpath(path, TOP)

if __name__ == "__main__":
    main()

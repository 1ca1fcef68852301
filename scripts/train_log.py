#!/usr/bin/python3
"""A training log's columns by name (model/data/train_log.h), for the scripts: the raw cells of the named
columns of every epoch row, comma-separated, one row per line ("# " lines skipped).

    scripts/train_log.py LOG COLUMN [COLUMN...] [--header]   (--header: the names first, as a CSV header)
"""
import sys


def read(path):
    """(columns, rows of raw cells) of a train.log."""
    columns, rows = None, []
    for line in open(path).read().splitlines():
        if not line or line.startswith("#"):
            continue
        cells = line.split(",")
        if columns is None:
            if cells[0] != "epoch":
                sys.exit(f"train_log: {path}: expected the header (epoch,mdn,...), found {line[:40]!r}")
            columns = cells
            continue
        rows.append(cells)
    if columns is None:
        sys.exit(f"train_log: {path}: no header: not a training log")
    return columns, rows


def main(argv):
    header = "--header" in argv
    args = [a for a in argv if a != "--header"]
    if len(args) < 2:
        sys.exit(__doc__.strip().splitlines()[-1].strip())
    path, names = args[0], args[1:]
    columns, rows = read(path)
    missing = [n for n in names if n not in columns]
    if missing:
        sys.exit(f"train_log: {path}: no column {', '.join(missing)} (it has {', '.join(columns)})")
    at = [columns.index(n) for n in names]
    if header:
        print(",".join(names))
    for r in rows:
        print(",".join(r[i] for i in at))


if __name__ == "__main__":
    main(sys.argv[1:])

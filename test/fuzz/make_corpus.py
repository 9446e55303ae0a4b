#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets from the lit tests.

    make_corpus.py LIT_DIR OUT_DIR

For each target, OUT_DIR/<target>/ gets one file per seed, named by its
content's hash:
  prepass, syntax_lowering, ocepp: the .oce inputs of test/lit, without
      their comment-only lines (RUN, CHECK and prose), cut at top-level
      blank lines into pieces of at most 2 KiB (the ocepp seeds also
      without #include lines: its in-memory file system has no headers);
  dimension_spec: the text of every 'dimension:' declaration.
The committed corpora are these seeds after a libFuzzer merge (-merge=1)
kept those that add coverage (docs/fuzzing.md).
"""
import hashlib
import pathlib
import re
import sys

MAX_PIECE = 2048


def code_of(text, keep_includes):
    lines = []
    for line in text.splitlines(keepends=True):
        stripped = line.strip()
        if stripped.startswith("//"):
            continue
        if not keep_includes and stripped.startswith("#include"):
            continue
        lines.append(line)
    return "".join(lines)


def pieces(text):
    """Cuts text at blank lines outside braces into pieces <= MAX_PIECE."""
    out, current, depth = [], "", 0
    for line in text.splitlines(keepends=True):
        current += line
        depth += line.count("{") - line.count("}")
        if line.strip() == "" and depth <= 0 and len(current) >= MAX_PIECE // 2:
            out.append(current)
            current = ""
    if current.strip():
        out.append(current)
    return [p for p in out if p.strip() and len(p) <= MAX_PIECE]


def write(out_dir, data):
    out_dir.mkdir(parents=True, exist_ok=True)
    name = hashlib.sha1(data).hexdigest()
    (out_dir / name).write_bytes(data)


def main():
    lit, out = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    specs = set()
    for path in sorted(lit.rglob("*.oce")):
        raw = path.read_bytes()
        try:
            text = raw.decode("utf-8")
        except UnicodeDecodeError:
            continue
        for target, keep in (("prepass", True), ("syntax_lowering", True),
                             ("ocepp", False)):
            for piece in pieces(code_of(text, keep)):
                write(out / target, piece.encode("utf-8"))
        for spec in re.findall(r"dimension\s*:([^;{}\n]*);", text):
            specs.add(spec)
    for spec in sorted(specs):
        write(out / "dimension_spec", spec.encode("utf-8"))


if __name__ == "__main__":
    main()

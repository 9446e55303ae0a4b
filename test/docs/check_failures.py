#!/usr/bin/env python3
"""Checks that docs/failures.md lists every failure message a user can meet.

Enumerated from the sources, so that a new message cannot go undocumented:
  - every diagnostic id in ocepp's DiagnosticKinds.def (and no stale one);
  - the driver's messages written outside that table (Isolation.cpp);
  - every exception class of the runtime (runtime/include);
  - every place a runtime message names as its origin: the text before the
    first ':' (or quote, or parenthesis) of each `throw <Class>("...` and of
    each warn("...") in runtime/src and runtime/include.
Each must appear in docs/failures.md between backquotes.

Usage: check_failures.py <source dir>      (exit 1 and a list if not)
"""
import os
import re
import sys


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def sources(root, dirs):
    for d in dirs:
        for base, _, files in os.walk(os.path.join(root, d)):
            for name in sorted(files):
                if name.endswith((".cpp", ".h", ".def")):
                    path = os.path.join(base, name)
                    yield os.path.relpath(path, root), read(path)


def origin(literal):
    """'oce::BandMatrix::inverse: needs...' -> 'oce::BandMatrix'."""
    if literal.startswith("--"):
        return re.match(r"--[\w-]+=?", literal).group(0)
    m = re.match(r"[A-Za-z_][\w.-]*(?:::[\w.-]+)*(?: [A-Za-z]+)*?"
                 r"(?=\s*(?::(?!:)|'|\(|$))", literal)
    if not m:
        return None
    who = m.group(0).strip()
    parts = who.split("::")
    # A class and a member: the class is the origin (oce:: is kept).
    keep = 2 if parts[0] == "oce" and len(parts) > 1 else 1
    return "::".join(parts[:keep])


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else "."
    doc = read(os.path.join(root, "docs", "failures.md"))
    quoted = set(re.findall(r"`([^`\n]+)`", doc))
    quoted_text = "\n".join(quoted)
    missing = []

    # ocepp: the diagnostic table.
    table = read(os.path.join(root, "ocepp/include/ocepp/Basic/"
                                    "DiagnosticKinds.def"))
    ids = re.findall(r"^DIAG\((\w+),", table, re.M)
    if len(ids) < 50:
        missing.append("(found only %d diagnostic ids: has the .def "
                       "format changed?)" % len(ids))
    for i in ids:
        if i not in quoted:
            missing.append("ocepp diagnostic `%s`" % i)
    for i in sorted(set(re.findall(r"`((?:err|warn|note)_\w+)`", doc))):
        if i not in ids:
            missing.append("stale: docs/failures.md names `%s`, which "
                           "DiagnosticKinds.def no longer has" % i)

    # ocepp: messages the driver writes itself.
    iso = read(os.path.join(root, "ocepp/lib/Driver/Isolation.cpp"))
    for text in re.findall(r'Err << "ocepp: error: ([^"]+)"', iso):
        text = text.strip()
        if text not in quoted_text:
            missing.append("ocepp driver message `%s`" % text)

    # The runtime: exception classes.
    classes = {"Error"}
    for path, text in sources(root, ["runtime/include"]):
        classes.update(re.findall(
            r"class (\w+) : public (?:oce::)?Error\b", text))
    for c in sorted(classes):
        if c not in quoted:
            missing.append("runtime exception class `%s`" % c)

    # The runtime: where each message says it comes from.
    origins = {}
    for path, text in sources(root, ["runtime/src", "runtime/include"]):
        for cls, lit in re.findall(
                r'\bthrow\s+(\w+)\(\s*(?:std::string\()?"([^"]*)"', text):
            if cls not in classes:
                continue  # a helper that adds its own prefix
            who = origin(lit)
            if who:
                origins.setdefault(who, set()).add(path)
        for lit in re.findall(r'\bwarn\(\s*"([^"]*)"', text):
            who = origin(lit)
            if who:
                origins.setdefault(who, set()).add(path)
    if len(origins) < 40:
        missing.append("(found only %d runtime message origins: has the "
                       "throw style changed?)" % len(origins))
    for who in sorted(origins):
        if who not in quoted:
            missing.append("runtime messages from `%s` (%s)" %
                           (who, ", ".join(sorted(origins[who]))))

    if missing:
        print("docs/failures.md does not document:")
        for m in missing:
            print("  " + m)
        return 1
    print("docs/failures.md documents %d ocepp diagnostics, %d runtime "
          "exception classes and %d runtime message origins" %
          (len(ids), len(classes), len(origins)))
    return 0


if __name__ == "__main__":
    sys.exit(main())

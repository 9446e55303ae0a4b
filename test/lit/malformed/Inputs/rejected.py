#!/usr/bin/env python3
"""Runs ocepp on input it must reject and checks how it rejects it.

  rejected.py OCEPP ARGS... -o OUT ...

OUT is removed first. Then ocepp must exit with status 1 (not another
status, not a signal: a crash is never a rejection) within the time limit,
and OUT must not exist afterwards. ocepp's stderr is copied to stdout for
FileCheck, so each test states its own expected diagnostic.
"""
import os
import subprocess
import sys

TIME_LIMIT_S = 300


def main():
    args = sys.argv[1:]
    if "-o" not in args or args.index("-o") + 1 >= len(args):
        sys.exit("rejected.py: give the output file with -o")
    out = args[args.index("-o") + 1]
    if os.path.exists(out):
        os.remove(out)
    try:
        run = subprocess.run(args, stdout=subprocess.DEVNULL,
                             stderr=subprocess.PIPE, timeout=TIME_LIMIT_S)
    except subprocess.TimeoutExpired:
        sys.exit(f"rejected.py: ocepp did not finish in {TIME_LIMIT_S} s")
    sys.stdout.write(run.stderr.decode("utf-8", "backslashreplace"))
    sys.stdout.flush()
    if run.returncode != 1:
        sys.exit(f"rejected.py: exit status {run.returncode}, expected 1")
    if os.path.exists(out):
        sys.exit(f"rejected.py: {out} was written for a rejected program")


if __name__ == "__main__":
    main()

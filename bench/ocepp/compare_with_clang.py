#!/usr/bin/env python3
"""ocepp against clang++-16 -fsyntax-only on the same file and flags.

ocepp's whole run (pre-pass, Clang's parse and Sema, analyses, emission of
the C++) is timed against Clang parsing the same file. The two commands are
run alternately, so that drift in the machine's speed hits both alike, and
the medians of their CPU times (user + system) are compared.

  compare_with_clang.py --ocepp OCEPP --clang CLANGXX [--runs N] [--out F]
                        [-- flags...] INPUT
"""
import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time


def timed(cmd):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def main():
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--ocepp", required=True)
    p.add_argument("--clang", required=True)
    p.add_argument("--runs", type=int, default=20)
    p.add_argument("--warmup", type=int, default=3)
    p.add_argument("--out", help="also write the result as Markdown here")
    p.add_argument("--clang-on-output", action="store_true",
                   help="clang parses ocepp's output instead of the input")
    p.add_argument("input")
    p.add_argument("flags", nargs="*")
    a = p.parse_args()

    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "out.cpp")
        clang_input = a.input
        if a.clang_on_output:
            subprocess.run([a.ocepp, a.input, "-o", out] + a.flags, check=True)
            clang_input = os.path.join(tmp, "lowered.cpp")
            os.replace(out, clang_input)
        commands = {
            "ocepp": [a.ocepp, a.input, "-o", out] + a.flags,
            "clang++ -fsyntax-only": [a.clang, "-fsyntax-only", "-x", "c++"]
                                     + a.flags + [clang_input],
        }
        for _ in range(a.warmup):
            for cmd in commands.values():
                timed(cmd)
        results = {name: {"wall": [], "cpu": []} for name in commands}
        for _ in range(a.runs):
            for name, cmd in commands.items():
                wall, cpu = timed(cmd)
                results[name]["wall"].append(wall)
                results[name]["cpu"].append(cpu)

    def row(name):
        r = results[name]
        return (f"| `{name}` | {statistics.median(r['cpu']):.3f} | "
                f"{min(r['cpu']):.3f} | {statistics.median(r['wall']):.3f} |")

    ratio_cpu = (statistics.median(results["ocepp"]["cpu"]) /
                 statistics.median(results["clang++ -fsyntax-only"]["cpu"]))
    ratio_min = (min(results["ocepp"]["cpu"]) /
                 min(results["clang++ -fsyntax-only"]["cpu"]))
    lines = [
        f"{a.runs} alternating runs of each after {a.warmup} warm-up runs; "
        f"input `{os.path.basename(a.input)}`"
        + (" (clang parses ocepp's output)" if a.clang_on_output else "")
        + f", flags `{' '.join(a.flags)}`",
        "",
        "| command | median CPU [s] | min CPU [s] | median wall [s] |",
        "|:---|---:|---:|---:|",
        row("ocepp"),
        row("clang++ -fsyntax-only"),
        "",
        f"ocepp / clang++ -fsyntax-only: {ratio_cpu:.3f} (median CPU), "
        f"{ratio_min:.3f} (min CPU)",
    ]
    text = "\n".join(lines) + "\n"
    sys.stdout.write(text)
    if a.out:
        with open(a.out, "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()

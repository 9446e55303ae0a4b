#!/usr/bin/env python3
"""Runs ocepp on a file it may not read; prints ocepp's stderr, exits with
its status. Input of bad-input.test.

Root reads any file, so as root the run is made as 'nobody'. Nobody may not
be able to reach this build tree (a clone under /root, say), so ocepp and the
file are copied to a fresh world-readable folder first.
"""
import os
import shutil
import subprocess
import sys
import tempfile

ocepp = sys.argv[1]
work = tempfile.mkdtemp(prefix="ocepp-unreadable-")
try:
    os.chmod(work, 0o755)
    exe = os.path.join(work, "ocepp")
    shutil.copy2(ocepp, exe)
    os.chmod(exe, 0o755)
    secret = os.path.join(work, "secret.oce")
    with open(secret, "w") as f:
        f.write("int a;\n")
    os.chmod(secret, 0o000)
    cmd = [exe, secret, "-o", "-"]
    if os.geteuid() == 0:
        cmd = ["setpriv", "--reuid=65534", "--regid=65534", "--clear-groups"] + cmd
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       text=True)
    sys.stdout.write(r.stdout + r.stderr)
    sys.exit(r.returncode)
finally:
    shutil.rmtree(work, ignore_errors=True)

#!/usr/bin/python3
"""A generated page is what its report script renders from its template and committed data:
renders it into a temporary file (SCRIPT --output) and fails, printing a unified diff, where the
committed page differs. Needs no campaign, no measurement and no build.

Usage: report_is_current.py SCRIPT PAGE [ROOT]   (paths relative to the repository root), e.g.
       report_is_current.py scripts/validation/report.py docs/validation.md"""
import difflib
import os
import subprocess
import sys
import tempfile

ROOT = os.path.abspath(sys.argv[3] if len(sys.argv) > 3 else os.path.join(os.path.dirname(__file__), "..", ".."))
REPORT = os.path.join(ROOT, sys.argv[1])
PAGE = sys.argv[2]
COMMITTED = os.path.join(ROOT, PAGE)


def main():
    with tempfile.TemporaryDirectory() as scratch:
        rendered = os.path.join(scratch, os.path.basename(PAGE))
        run = subprocess.run([sys.executable, REPORT, "--output", rendered], capture_output=True, text=True, timeout=60)
        if run.returncode != 0:
            sys.stdout.write(run.stdout)
            sys.stderr.write(run.stderr)
            print(f"FAIL: {REPORT} exited with {run.returncode}")
            return 1
        with open(rendered) as f:
            new = f.readlines()
    with open(COMMITTED) as f:
        old = f.readlines()
    if new == old:
        print(f"ok: {COMMITTED} is what {sys.argv[1]} renders ({len(old)} lines)")
        return 0
    sys.stdout.writelines(difflib.unified_diff(old, new, f"{PAGE} (committed)", f"{PAGE} ({sys.argv[1]})"))
    print(f"\nFAIL: {PAGE} is not what {sys.argv[1]} renders: edit its template (.in.md) or data and rerun the script")
    return 1


if __name__ == "__main__":
    sys.exit(main())

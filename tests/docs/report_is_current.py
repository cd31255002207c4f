#!/usr/bin/python3
"""docs/validation.md is what scripts/validation/report.py renders from docs/validation.in.md and the
summary CSVs under docs/validation/data/: renders it into a temporary file (report.py --output) and
fails, printing a unified diff, where the committed file differs. Needs no campaign and no build."""
import difflib
import os
import subprocess
import sys
import tempfile

ROOT = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", ".."))
REPORT = os.path.join(ROOT, "scripts", "validation", "report.py")
COMMITTED = os.path.join(ROOT, "docs", "validation.md")


def main():
    with tempfile.TemporaryDirectory() as scratch:
        rendered = os.path.join(scratch, "validation.md")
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
        print(f"ok: {COMMITTED} is what report.py renders ({len(old)} lines)")
        return 0
    sys.stdout.writelines(difflib.unified_diff(old, new, "docs/validation.md (committed)",
                                               "docs/validation.md (report.py)"))
    print("\nFAIL: docs/validation.md is not what scripts/validation/report.py renders: edit docs/validation.in.md "
          "or docs/validation/data/ and rerun scripts/validation/report.py")
    return 1


if __name__ == "__main__":
    sys.exit(main())

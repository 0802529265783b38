#!/usr/bin/env python3
"""Checks two rules of the tree that no compiler enforces.

- No source file (C++, Python, CMake, shell) is over 500 lines: a file a
  reader can hold in one sitting.
- No file refers to this project's tracker by number: a reader of the
  repository has no tracker, so code and docs name the capability instead.
  Upstream references keep their project's name ("MoveIt #1001").

  tests/repo/check_tree.py REPO_ROOT

Prints one line per offence (file:line and what) and exits 1 when there is
any, 0 otherwise, 2 on bad arguments.
"""
import pathlib
import re
import subprocess
import sys

MAX_LINES = 500
SOURCE_SUFFIXES = {".cpp", ".hpp", ".h", ".py", ".cmake", ".sh", ".proto"}
# The word "issue" (or "issues"), an optional "#", then a number.
TRACKER_REFERENCE = re.compile(r"\bissues?\s*#?\s*\d+", re.IGNORECASE)


def tracked_files(root):
    out = subprocess.run(["git", "-C", str(root), "ls-files", "-z"], check=True, stdout=subprocess.PIPE).stdout
    return [root / p for p in out.decode().split("\0") if p]


def main():
    if len(sys.argv) != 2 or not pathlib.Path(sys.argv[1]).is_dir():
        print("usage: check_tree.py REPO_ROOT", file=sys.stderr)
        return 2
    root = pathlib.Path(sys.argv[1]).resolve()
    offences = []
    for path in tracked_files(root):
        if not path.is_file():
            continue
        try:
            text = path.read_text(encoding="utf-8")
        except (UnicodeDecodeError, OSError):
            continue  # binary assets
        rel = path.relative_to(root)
        lines = text.splitlines()
        if (path.suffix in SOURCE_SUFFIXES or path.name == "CMakeLists.txt") and len(lines) > MAX_LINES:
            offences.append(f"{rel}: {len(lines)} lines, more than {MAX_LINES}")
        for number, line in enumerate(lines, 1):
            match = TRACKER_REFERENCE.search(line)
            if match:
                offences.append(f"{rel}:{number}: refers to a tracker issue ('{match.group(0)}'); name the capability")
    for offence in offences:
        print(offence)
    print(f"check_tree: {len(offences)} offences in {root}")
    return 1 if offences else 0


if __name__ == "__main__":
    sys.exit(main())

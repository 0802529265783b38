#!/usr/bin/env python3
"""Checks that two builds of tandem make the same plans.

Runs every scenario in a directory with two `tandem` binaries (same seed,
pictures off, each with its own fresh knowledge cache) and compares their
report.json files, timings aside: every value the older build reports must be
equal in the newer one. Keys that only the newer build writes are listed, not
failed, so a report may grow.

When the scenario format changed between the builds, --old-scenarios gives
the old build its own copy of the scenarios (the files as they were before
the migration): each new file is run by the new build and the old file of
the same name by the old build. A new scenario with no old file of its name
fails; old files with no new one are listed.

  scripts/compare_reports.py OLD_TANDEM NEW_TANDEM [--scenarios DIR] [--old-scenarios DIR] [--out DIR]

Exit 0 when every scenario's reports agree, 1 when any differs, 2 on bad
arguments.
"""
import argparse
import json
import math
import os
import pathlib
import subprocess
import sys
import tempfile

# Keys whose values are wall-clock times or output locations: they differ
# between any two runs.
IGNORED_KEYS = {"ms", "total_ms", "plan_ms", "execute_ms", "setup_ms", "image", "journal", "report_html"}


def ignored(key):
    return key in IGNORED_KEYS or key.endswith("_ms")


def compare(old, new, path, differences, added):
    """Appends to `differences` each place where `new` does not repeat `old`."""
    if isinstance(old, dict):
        if not isinstance(new, dict):
            differences.append(f"{path}: object became {type(new).__name__}")
            return
        for key, value in old.items():
            if ignored(key):
                continue
            if key not in new:
                differences.append(f"{path}.{key}: missing")
            else:
                compare(value, new[key], f"{path}.{key}", differences, added)
        added.extend(f"{path}.{key}" for key in new if key not in old and not ignored(key))
    elif isinstance(old, list):
        if not isinstance(new, list) or len(old) != len(new):
            differences.append(f"{path}: list of {len(old)} became {len(new) if isinstance(new, list) else new!r}")
            return
        for i, (a, b) in enumerate(zip(old, new)):
            compare(a, b, f"{path}[{i}]", differences, added)
    elif isinstance(old, float) and isinstance(new, (int, float)):
        # Same code and flags give the same floating point; the tolerance
        # only forgives the last bit of a printed double.
        if not math.isclose(old, new, rel_tol=1e-12, abs_tol=1e-12):
            differences.append(f"{path}: {old!r} became {new!r}")
    elif old != new:
        differences.append(f"{path}: {old!r} became {new!r}")


def run(tandem, scenario, out_dir, cache_dir):
    env = dict(os.environ, TANDEM_CACHE_DIR=str(cache_dir))
    proc = subprocess.run([tandem, "run", str(scenario), "--out", str(out_dir), "--no-images"],
                          env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    report = out_dir / "report.json"
    if not report.exists():
        raise RuntimeError(f"{tandem} wrote no report for {scenario} (exit {proc.returncode}):\n{proc.stdout}")
    with open(report) as f:
        return json.load(f)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("old")
    parser.add_argument("new")
    parser.add_argument("--scenarios", default=str(pathlib.Path(__file__).resolve().parent.parent / "scenarios"),
                        help="the scenarios the new build runs (default: the repository's scenarios/)")
    parser.add_argument("--old-scenarios", default=None,
                        help="the scenarios the old build runs, matched by file name (default: --scenarios)")
    parser.add_argument("--out", default=None, help="where the two runs write (default: a new temp directory)")
    args = parser.parse_args()
    for binary in (args.old, args.new):
        if not os.access(binary, os.X_OK):
            print(f"compare_reports: '{binary}' is not an executable tandem", file=sys.stderr)
            return 2
    scenarios = sorted(pathlib.Path(args.scenarios).glob("*.yaml"))
    if not scenarios:
        print(f"compare_reports: no *.yaml in '{args.scenarios}'", file=sys.stderr)
        return 2
    old_dir = pathlib.Path(args.old_scenarios or args.scenarios)
    if not old_dir.is_dir():
        print(f"compare_reports: --old-scenarios '{old_dir}' is not a directory", file=sys.stderr)
        return 2
    unmatched = sorted(p.name for p in old_dir.glob("*.yaml") if not (pathlib.Path(args.scenarios) / p.name).exists())
    if unmatched:
        print(f"compare_reports: old scenarios with no new file of their name (not compared): {', '.join(unmatched)}")
    out = pathlib.Path(args.out or tempfile.mkdtemp(prefix="tandem-compare-"))
    failed = 0
    for scenario in scenarios:
        old_scenario = old_dir / scenario.name
        if not old_scenario.exists():
            print(f"{scenario.name}: NO OLD SCENARIO (no {scenario.name} in {old_dir})")
            failed += 1
            continue
        try:
            reports = [run(binary, path, out / side / scenario.stem, out / side / "cache")
                       for side, binary, path in (("old", args.old, old_scenario), ("new", args.new, scenario))]
        except RuntimeError as e:
            # Typically the old build rejecting a migrated file: give it the
            # old files with --old-scenarios.
            print(f"{scenario.name}: NO REPORT: {e}")
            failed += 1
            continue
        differences, added = [], []
        compare(reports[0], reports[1], "report", differences, added)
        status = "same" if not differences else f"DIFFERENT ({len(differences)})"
        print(f"{scenario.name}: {status}" + (f"; new keys: {', '.join(sorted(set(added)))}" if added else ""))
        for line in differences[:20]:
            print(f"  {line}")
        failed += bool(differences)
    print(f"compare_reports: {len(scenarios) - failed} same, {failed} different, of {len(scenarios)} scenarios")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

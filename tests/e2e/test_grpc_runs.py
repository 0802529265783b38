#!/usr/bin/python3
"""End-to-end runs of `tandem run` against `tandem serve-twin` over gRPC, as
separate processes on 127.0.0.1. One case per call:

  same_final_world  make_accessible_three gives the same final world with
                    --target twin and --target grpc://127.0.0.1:PORT
                    (objects within 1 mm and 0.01 rad).
  kill_and_resume   the server is killed (SIGKILL) mid-trajectory of step 2:
                    the run reports `disconnected` within its deadline and the
                    journal holds step 1; a restarted server (same --state)
                    and `--resume` finish steps 2 and 3 without repeating 1.
  slip_twin_first   every release slips 5 cm (--fault slip=0.05): with
                    --twin-first and a retry the step fails on the observed
                    postcondition, replanned from the slipped pose, and the
                    report never claims the planned pose.
  corrupt_state     serve-twin --state with a corrupt file exits 2 with one
                    message naming the file and the key.

Usage: test_grpc_runs.py --case NAME --tandem PATH --source-dir DIR --work DIR
Exits 0 when every check holds; raises on the first failed check.
TANDEM_CACHE_DIR comes from the environment (ctest sets the build's cache).
"""
import argparse
import json
import re
import math
import os
import select
import shutil
import signal
import sqlite3
import subprocess
import sys
import time

# Faster than real time, so each case stays well under 30 s, yet slow enough
# that step 2's first trajectory lasts long enough to be killed mid-way
# (at 1x, make_accessible_three executes for 6.4 s, 12.6 s and 4.9 s).
KILL_TIME_SCALE = 2.0
# `tandem run` must give up within this long after the server dies (s): the
# GrpcDriver's call deadline and reconnect backoff, plus the report.
DISCONNECT_DEADLINE = 5.0
SLIP = 0.05  # m, along world +x (slip_azimuth 0)


def check(condition, what):
    if not condition:
        raise AssertionError(what)


def distance(a, b):
    return math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)))


def angle_between(qa, qb):
    """Rotation angle (rad) between two unit quaternions [w, x, y, z]."""
    dot = abs(sum(x * y for x, y in zip(qa, qb)))
    return 2.0 * math.acos(min(1.0, dot))


class Paths:
    def __init__(self, args):
        self.tandem = args.tandem
        self.source = args.source_dir
        self.work = args.work
        self.assets = os.path.join(self.source, "scenarios")
        self.three = os.path.join(self.source, "scenarios", "make_accessible_three.yaml")
        self.slip_scenario = os.path.join(self.source, "tests", "data", "scenarios", "e2e_slip_retry.yaml")

    def at(self, *parts):
        return os.path.join(self.work, *parts)


class Server:
    """A `tandem serve-twin` process on 127.0.0.1 with a free port."""

    def __init__(self, paths, scenario, *flags, name="server"):
        self.log = open(paths.at(name + ".stderr"), "w")
        self.proc = subprocess.Popen([paths.tandem, "serve-twin", scenario, "--listen", "127.0.0.1:0",
                                      "--asset-path", paths.assets, *flags],
                                     stdout=subprocess.PIPE, stderr=self.log, text=True)
        ready, _, _ = select.select([self.proc.stdout], [], [], 30.0)
        check(ready, "serve-twin printed nothing within 30 s")
        line = self.proc.stdout.readline().strip()
        prefix = "listening on 127.0.0.1:"
        check(line.startswith(prefix), f"serve-twin's first line is {line!r}")
        self.url = "grpc://127.0.0.1:" + line[len(prefix):]

    def kill(self):
        self.proc.send_signal(signal.SIGKILL)
        self.proc.wait(timeout=10)

    def stop(self):
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        self.log.close()


def tandem_run(paths, scenario, out, *flags, timeout=60.0):
    """Runs `tandem run` to its end; returns (exit code, stdout, report)."""
    shutil.rmtree(out, ignore_errors=True)
    done = subprocess.run([paths.tandem, "run", scenario, "--no-images", "--out", out, "--asset-path", paths.assets,
                           *flags], capture_output=True, text=True, timeout=timeout)
    report = None
    if os.path.exists(os.path.join(out, "report.json")):
        with open(os.path.join(out, "report.json")) as f:
            report = json.load(f)
    return done.returncode, done.stdout + done.stderr, report


def final_objects(report):
    return report["steps"][-1]["world_after"]["objects"]


def journal_rows(journal, sql, args=()):
    """A read-only query of the journal while the writer may hold it (WAL)."""
    db = sqlite3.connect(f"file:{journal}?mode=ro", uri=True, timeout=1.0)
    try:
        db.row_factory = sqlite3.Row
        return [dict(r) for r in db.execute(sql, args)]
    finally:
        db.close()


def world_objects(json_text):
    return json.loads(json_text)["objects"]


# --- cases -----------------------------------------------------------------------


def same_final_world(paths):
    code, log, twin = tandem_run(paths, paths.three, paths.at("twin"), "--target", "twin")
    check(code == 0, f"--target twin exited {code}:\n{log}")
    server = Server(paths, paths.three, "--time-scale", "0")
    try:
        code, log, grpc = tandem_run(paths, paths.three, paths.at("grpc"), "--target", server.url)
        check(code == 0, f"--target {server.url} exited {code}:\n{log}")
    finally:
        server.stop()
    a, b = final_objects(twin), final_objects(grpc)
    check(sorted(a) == sorted(b) == ["bottle", "mug", "small_box"], f"objects {sorted(a)} vs {sorted(b)}")
    worst_m = max(distance(a[n]["xyz"], b[n]["xyz"]) for n in a)
    worst_rad = max(angle_between(a[n]["quat_wxyz"], b[n]["quat_wxyz"]) for n in a)
    print(f"same_final_world: max position difference {worst_m * 1000:.6f} mm, "
          f"max orientation difference {worst_rad:.3e} rad over {len(a)} objects")
    check(worst_m <= 0.001, f"final positions differ by {worst_m * 1000:.3f} mm (limit 1 mm)")
    check(worst_rad <= 0.01, f"final orientations differ by {worst_rad:.4f} rad (limit 0.01)")
    # Every object was actually moved (the comparison is not of two idle worlds).
    start = twin["world_initial"]["objects"]
    for n in a:
        check(distance(a[n]["xyz"], start[n]["xyz"]) > 0.05, f"{n} did not move")


def wait_for_step_state(journal, run, index, states, proc, timeout):
    """Polls the journal until step `index` of `run` is in one of `states`."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        check(proc.poll() is None, f"tandem run exited ({proc.returncode}) before step {index} was {states}")
        if os.path.exists(journal):
            try:
                rows = journal_rows(journal, "SELECT state FROM steps WHERE run_id = ? AND idx = ?", (run, index))
            except sqlite3.OperationalError:  # the schema is being created
                rows = []
            if rows and rows[0]["state"] in states:
                return rows[0]["state"]
        time.sleep(0.01)
    raise AssertionError(f"step {index} did not reach {states} within {timeout} s")


def kill_and_resume(paths):
    state = paths.at("twin_state.json")
    journal = paths.at("journal.sqlite")
    for f in (state, journal, journal + "-wal", journal + "-shm"):
        if os.path.exists(f):
            os.remove(f)
    scale = ["--time-scale", str(KILL_TIME_SCALE), "--state", state]

    # Run 1: the server dies while step 2 executes.
    server = Server(paths, paths.three, *scale, name="server1")
    out1 = paths.at("run1")
    shutil.rmtree(out1, ignore_errors=True)
    run1 = subprocess.Popen([paths.tandem, "run", paths.three, "--no-images", "--out", out1, "--asset-path",
                             paths.assets, "--target", server.url, "--journal", journal],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        # Planned (its plan committed) means executing: the first trajectory,
        # the approach, takes ~1 s at this time scale.
        wait_for_step_state(journal, 1, 2, {"planned"}, run1, timeout=25.0)
        time.sleep(0.1)
        server.kill()
        killed_at = time.monotonic()
        log1, _ = run1.communicate(timeout=30)
        gave_up_after = time.monotonic() - killed_at
    finally:
        if run1.poll() is None:
            run1.kill()
            run1.wait()
        server.stop()
    print(f"kill_and_resume: tandem run exited {run1.returncode} {gave_up_after:.2f} s after the server was killed")
    check(run1.returncode == 1, f"run 1 exited {run1.returncode}, expected 1:\n{log1}")
    check(gave_up_after <= DISCONNECT_DEADLINE,
          f"run 1 took {gave_up_after:.2f} s to give up (limit {DISCONNECT_DEADLINE} s)")

    with open(os.path.join(out1, "report.json")) as f:
        report1 = json.load(f)
    steps = report1["steps"]
    check([s["status"] for s in steps] == ["succeeded", "failed", "skipped"], f"run 1 steps {[s['status'] for s in steps]}")
    # Killed mid-trajectory: the approach, step 2's first trajectory, was in flight.
    check("action 'approach' disconnected" in steps[1]["reason"], f"step 2's reason: {steps[1]['reason']!r}")
    print(f"kill_and_resume: step 2 failed: {steps[1]['reason']}")

    runs = journal_rows(journal, "SELECT id, status FROM runs ORDER BY id")
    check(runs == [{"id": 1, "status": "failed"}], f"journal runs {runs}")
    rows = {r["idx"]: r for r in journal_rows(journal, "SELECT * FROM steps WHERE run_id = 1")}
    check(rows[1]["state"] == "succeeded", f"journal step 1 is {rows[1]['state']}")
    check(rows[2]["state"] == "failed" and "disconnected" in rows[2]["reason"],
          f"journal step 2 is {rows[2]['state']}: {rows[2]['reason']!r}")
    check(rows[2]["plan"] != "", "journal step 2 holds no plan")
    step1_world = world_objects(rows[1]["world"])
    check(distance(step1_world["mug"]["xyz"], steps[0]["world_after"]["objects"]["mug"]["xyz"]) < 1e-9,
          "journal and report disagree on step 1's world")

    # The server saved its world after each completed call: killed mid-way
    # through step 2's first trajectory, that is step 1's world, the bottle
    # not yet touched.
    with open(state) as f:
        saved = json.load(f)
    check(saved["held_object"] is None, f"the saved state holds {saved['held_object']}")
    mug_gap = distance(saved["objects"]["mug"]["xyz"], step1_world["mug"]["xyz"])
    bottle_gap = distance(saved["objects"]["bottle"]["xyz"], report1["world_initial"]["objects"]["bottle"]["xyz"])
    print(f"kill_and_resume: saved state vs step 1's world: mug {mug_gap * 1000:.4f} mm, "
          f"bottle vs its start {bottle_gap * 1000:.4f} mm")
    check(mug_gap < 0.001, f"saved mug is {mug_gap * 1000:.3f} mm from step 1's world")
    check(bottle_gap < 0.001, f"saved bottle moved {bottle_gap * 1000:.3f} mm: the kill was not in step 2's approach")

    # Run 2: a restarted server on another port, from the saved world.
    server = Server(paths, paths.three, *scale, name="server2")
    try:
        code, log2, report2 = tandem_run(paths, paths.three, paths.at("run2"), "--target", server.url,
                                         "--resume", journal)
    finally:
        server.stop()
    check(code == 0, f"the resumed run exited {code}:\n{log2}")
    check("[1/3]" not in log2, f"the resumed run started step 1 again:\n{log2}")
    check("[2/3] bottle: succeeded" in log2 and "[3/3] small_box: succeeded" in log2, f"resumed run:\n{log2}")
    steps = report2["steps"]
    check([s["status"] for s in steps] == ["succeeded"] * 3, f"resumed steps {[s['status'] for s in steps]}")
    check(steps[0]["completed_in_run"] == 1, f"step 1 completed_in_run {steps[0]['completed_in_run']}")
    check(steps[1]["completed_in_run"] is None and steps[2]["completed_in_run"] is None, "steps 2, 3 carried over?")
    # Carried over from the journal, not run: no plan, no execution time.
    check(steps[0]["plan"] is None and steps[0]["execute_ms"] == 0.0 and steps[0]["plan_ms"] == 0.0,
          f"step 1 was planned or executed again: plan_ms {steps[0]['plan_ms']}, execute_ms {steps[0]['execute_ms']}")
    check(report1["steps"][0]["execute_ms"] > 0.0, "run 1 did not execute step 1")
    check(report2["expectations_met"] and report2["success"], f"expectations: {report2['expectations']}")
    # The restarted twin kept its world: the resumed run observed the mug
    # where step 1 left it, and it stays there.
    start_gap = distance(report2["world_initial"]["objects"]["mug"]["xyz"], step1_world["mug"]["xyz"])
    end_gap = distance(final_objects(report2)["mug"]["xyz"], step1_world["mug"]["xyz"])
    print(f"kill_and_resume: resumed run observed the mug {start_gap * 1000:.4f} mm from step 1's world, "
          f"ended {end_gap * 1000:.4f} mm from it")
    check(start_gap < 0.001, f"the restarted server lost the world: mug {start_gap * 1000:.3f} mm away")
    check(end_gap < 0.005, f"the mug moved {end_gap * 1000:.3f} mm in the resumed run")

    runs = journal_rows(journal, "SELECT id, status, resumed_from FROM runs ORDER BY id")
    check(runs == [{"id": 1, "status": "resumed", "resumed_from": None},
                   {"id": 2, "status": "succeeded", "resumed_from": 1}], f"journal runs {runs}")
    rows = {r["idx"]: r for r in journal_rows(journal, "SELECT * FROM steps WHERE run_id = 2")}
    check(rows[1]["completed_in_run"] == 1, f"journal run 2 step 1 completed_in_run {rows[1]['completed_in_run']}")
    check([rows[i]["state"] for i in (1, 2, 3)] == ["succeeded"] * 3, "journal run 2 states")


def slip_twin_first(paths):
    state = paths.at("slip_state.json")
    if os.path.exists(state):
        os.remove(state)
    server = Server(paths, paths.slip_scenario, "--time-scale", "0", "--fault", f"slip={SLIP}", "--state", state)
    try:
        code, log, report = tandem_run(paths, paths.slip_scenario, paths.at("slip"), "--target", server.url,
                                       "--twin-first")
    finally:
        server.stop()
    check(code == 1, f"the slipping run exited {code}, expected 1 (the step fails):\n{log}")
    step = report["steps"][0]
    check(step["status"] == "failed", f"the mug step {step['status']}")
    check(step["attempts"] == 2, f"{step['attempts']} attempts, the policy allows 2")
    # The dry run on the twin's clone could not foresee the slip ...
    check(step["dry_run"] is not None and step["dry_run"]["passed"], f"dry run {step['dry_run']}")
    # ... the observed world after each release shows it.
    failures = step["attempt_failures"] + [step["reason"]]
    check(len(failures) == 2, f"failures {failures}")
    for f in failures:
        check("postcondition settle_motion: 'mug' moved" in f, f"failure does not name the postcondition: {f!r}")
    placed = step["plan"]["place_pose"]["xyz"]
    reported = step["world_after"]["objects"]["mug"]["xyz"]
    with open(state) as f:
        truth = json.load(f)["objects"]["mug"]["xyz"]
    off_plan = distance(reported, placed)
    off_truth = distance(reported, truth)
    print(f"slip_twin_first: reported mug {off_plan * 100:.2f} cm from the planned pose "
          f"(dx {(reported[0] - placed[0]) * 100:+.2f} cm), {off_truth * 1000:.4f} mm from the served world")
    check(off_truth < 0.005, f"the report's mug is {off_truth * 1000:.2f} mm from the served world")
    # The slip pushes the settled mug 5 cm along +x; it may slide or rock a
    # little further as it settles again, never back onto the plan.
    check(SLIP - 0.005 < off_plan < SLIP + 0.015,
          f"the report's mug is {off_plan * 100:.2f} cm from the plan, expected 5 cm (+1.5 cm of settling)")
    check(reported[0] - placed[0] > SLIP - 0.005, "the mug did not slip along +x")
    # The retry planned from the observed, slipped mug: attempt 2 grasped it
    # there and released it at its planned pose, where it slipped again (a
    # plan from the stale pose would have closed on nothing).
    for attempt, f in enumerate(failures, start=1):
        moved_cm = float(re.search(r"moved ([0-9.]+) cm", f).group(1))
        check(4.5 <= moved_cm <= 6.5, f"attempt {attempt}: the mug moved {moved_cm} cm, expected ~5: {f!r}")


def corrupt_state(paths):
    joints = {f"panda_joint{i}": 0.0 for i in range(1, 8)}
    joints.update(panda_joint2=-0.785, panda_joint4=-2.356, panda_joint6=1.571, panda_joint7=0.785,
                  panda_finger_joint1=0.04)
    good_pose = {"xyz": [0.40, -0.32, 0.741], "quat_wxyz": [1, 0, 0, 0]}
    base = {"format": "tandem.twin_state.v1", "stamp": 0.0, "joints": joints, "gripper_width": 0.08,
            "held_object": None, "objects": {n: dict(good_pose) for n in ("mug", "bottle", "small_box")}}

    def variant(change):
        doc = json.loads(json.dumps(base))
        change(doc)
        return json.dumps(doc)

    cases = {
        "not_json": ("{\"format\": \"tandem.twin_state.v1\", \"joints\": ", "not a JSON state file"),
        "wrong_format": (variant(lambda d: d.update(format="tandem.twin_state.v0")), "format"),
        "unknown_object": (variant(lambda d: d["objects"].update(teapot=good_pose)), "objects.teapot"),
        "missing_object": (variant(lambda d: d["objects"].pop("mug")), "objects.mug"),
        "missing_joint": (variant(lambda d: d["joints"].pop("panda_joint3")), "joints.panda_joint3"),
        "joint_not_a_number": (variant(lambda d: d["joints"].update(panda_joint1="zero")), "joints.panda_joint1"),
        "bad_quaternion": (variant(lambda d: d["objects"]["bottle"].update(quat_wxyz=[1, 1, 0, 0])),
                           "objects.bottle.quat_wxyz"),
        "short_position": (variant(lambda d: d["objects"]["small_box"].update(xyz=[0.4, 0.1])),
                           "objects.small_box.xyz"),
        "gripper_too_wide": (variant(lambda d: d.update(gripper_width=0.5)), "gripper_width"),
    }
    for name, (text, key) in cases.items():
        path = paths.at(f"corrupt_{name}.json")
        with open(path, "w") as f:
            f.write(text)
        done = subprocess.run([paths.tandem, "serve-twin", paths.three, "--listen", "127.0.0.1:0",
                               "--asset-path", paths.assets, "--state", path],
                              capture_output=True, text=True, timeout=30)
        err = done.stderr.strip()
        check(done.returncode == 2, f"{name}: exit {done.returncode}, expected 2\nstderr: {err}")
        check("listening" not in done.stdout, f"{name}: the server listened on a corrupt state")
        check("\n" not in err, f"{name}: expected one message line, got:\n{err}")
        check(os.path.basename(path) in err, f"{name}: the message does not name the file: {err}")
        check(key in err, f"{name}: the message does not name {key!r}: {err}")
        print(f"corrupt_state {name}: {err}")
    # The same document uncorrupted is accepted.
    path = paths.at("valid_state.json")
    with open(path, "w") as f:
        json.dump(base, f)
    server = Server(paths, paths.three, "--state", path, name="valid_state")
    server.stop()
    check(server.proc.returncode == 0, f"serve-twin on a valid state exited {server.proc.returncode}")
    # A missing directory is refused up front, not at the first write.
    done = subprocess.run([paths.tandem, "serve-twin", paths.three, "--asset-path", paths.assets, "--state",
                           paths.at("no_such_dir", "state.json")], capture_output=True, text=True, timeout=30)
    check(done.returncode == 2 and "no_such_dir" in done.stderr, f"missing dir: {done.returncode} {done.stderr}")


CASES = {f.__name__: f for f in (same_final_world, kill_and_resume, slip_twin_first, corrupt_state)}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--case", required=True, choices=sorted(CASES))
    parser.add_argument("--tandem", required=True)
    parser.add_argument("--source-dir", required=True)
    parser.add_argument("--work", required=True)
    args = parser.parse_args()
    paths = Paths(args)
    os.makedirs(paths.work, exist_ok=True)
    started = time.monotonic()
    CASES[args.case](paths)
    print(f"{args.case}: ok in {time.monotonic() - started:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())

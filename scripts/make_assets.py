#!/usr/bin/env python3
"""Generates tandem's scenario assets deterministically (Python 3, standard library only).

Writes, under scenarios/assets/:
  robots/panda/panda.urdf     a Franka Emika Panda-class arm with its parallel gripper
  objects/*.obj               mug, bottle, toy_horse, kettle, small_box (+ small_box.dae)
  supports/*.obj              table, box

Conventions for every mesh: metres, z up, the object frame at the centre of the
bottom (the object stands on z = 0), symbolic front along +x and top along +z.
Each mesh is a union of closed, outward-wound parts (parts may overlap); the
script checks every part for closedness and positive signed volume.

Run from anywhere:  python3 scripts/make_assets.py [--check]
  --check  regenerate in memory and fail if a file on disk differs.

The geometry, the file formats and the robot live in the package scripts/assets/
(one module per concept; see its __init__.py); this file only writes or checks
the files. Sources of the robot numbers are cited next to them in
scripts/assets/panda.py and in scenarios/assets/README.md.
"""
import os
import sys

from assets.linalg import apply, mat_mul, rotz, trans
from assets.mesh_files import dae_text, obj_text
from assets.objects import HEADERS, OBJECTS, SUPPORTS
from assets.panda import HAND_YAW, TCP_OFFSET, arm_frames_q0
from assets.panda_urdf import make_urdf

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
ASSETS = os.path.join(ROOT, "scenarios", "assets")


def generate():
    files = {}
    report = []
    for name, builder in list(OBJECTS.items()) + list(SUPPORTS.items()):
        mesh = builder()
        sub_dir = "objects" if name in OBJECTS else "supports"
        files[os.path.join(sub_dir, name + ".obj")] = obj_text(mesh, HEADERS[name])
        if name == "small_box":
            files[os.path.join(sub_dir, name + ".dae")] = dae_text(mesh, HEADERS[name])
        assert len(mesh.t) <= 5000, name
        lo, hi = mesh.bounds()
        vol, cen = mesh.volume_and_centroid()
        assert vol > 0
        report.append("%-10s tris %5d  bounds x [%.4f, %.4f] y [%.4f, %.4f] z [%.4f, %.4f]  "
                      "volume %.3e m^3  centroid (%.4f, %.4f, %.4f)"
                      % (name, len(mesh.t), lo[0], hi[0], lo[1], hi[1], lo[2], hi[2], vol, *cen))
    files[os.path.join("robots", "panda", "panda.urdf")] = make_urdf()
    T0 = arm_frames_q0()
    f = T0[8]
    tcp = apply(mat_mul(f, mat_mul(rotz(HAND_YAW), trans(0, 0, TCP_OFFSET))), (0, 0, 0))
    report.append("panda q=0: link8 at (%.4f, %.4f, %.4f), TCP at (%.4f, %.4f, %.4f)"
                  % (f[0][3], f[1][3], f[2][3], *tcp))
    return files, report


def main(argv):
    check = "--check" in argv
    files, report = generate()
    stale = []
    for rel, text in sorted(files.items()):
        path = os.path.join(ASSETS, rel)
        if check:
            try:
                with open(path, "r", encoding="utf-8") as fh:
                    if fh.read() != text:
                        stale.append(rel)
            except FileNotFoundError:
                stale.append(rel)
            continue
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w", encoding="utf-8", newline="\n") as fh:
            fh.write(text)
    for line in report:
        print(line)
    if check and stale:
        print("stale or missing: " + ", ".join(stale))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

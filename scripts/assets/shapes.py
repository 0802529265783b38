"""Primitive parts, each closed and consistently wound: revolved profiles, ellipsoids,
boxes, swept tubes and upright cylinders, plus the arcs the tubes follow (metres)."""
import math

from .linalg import add, apply, cross, dot, scale, sub, trans, unit
from .mesh import Part


def revolve(profile, n):
    """Surface of revolution about z. `profile` is a list of (r, z) that starts and
    ends on the axis (r = 0): bottom pole, outward, up, back to the top pole."""
    assert profile[0][0] == 0 and profile[-1][0] == 0
    verts = []
    index = []  # per profile point: list of n vertex indices (poles repeat one index)
    for r, z in profile:
        if r == 0:
            verts.append((0.0, 0.0, z))
            index.append([len(verts) - 1] * n)
        else:
            row = []
            for j in range(n):
                th = 2.0 * math.pi * j / n
                verts.append((r * math.cos(th), r * math.sin(th), z))
                row.append(len(verts) - 1)
            index.append(row)
    tris = []
    for i in range(len(profile) - 1):
        for j in range(n):
            j1 = (j + 1) % n
            a, b = index[i][j], index[i][j1]
            c, d = index[i + 1][j1], index[i + 1][j]
            if a != b:
                tris.append((a, b, c))
            if c != d:
                tris.append((a, c, d))
    return Part(verts, tris)


def transformed(part, T):
    return Part([apply(T, p) for p in part.v], part.t)


def ellipsoid(center, semi, n_lon=24, n_lat=12):
    prof = [(0.0, -1.0)]
    for k in range(1, n_lat):
        phi = math.pi * k / n_lat
        prof.append((math.sin(phi), -math.cos(phi)))
    prof.append((0.0, 1.0))
    part = revolve(prof, n_lon)
    part.v = [(center[0] + semi[0] * x, center[1] + semi[1] * y, center[2] + semi[2] * z)
              for x, y, z in part.v]
    return part


def box(lo, hi):
    x0, y0, z0 = lo
    x1, y1, z1 = hi
    v = [(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0),
         (x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)]
    t = [(0, 2, 1), (0, 3, 2), (4, 5, 6), (4, 6, 7), (0, 1, 5), (0, 5, 4),
         (1, 2, 6), (1, 6, 5), (2, 3, 7), (2, 7, 6), (3, 0, 4), (3, 4, 7)]
    return Part(v, t)


def tube(path, radii, n=16, first_normal=None):
    """A closed tube swept along a polyline (parallel-transport frames), flat caps."""
    m = len(path)
    if isinstance(radii, (int, float)):
        radii = [float(radii)] * m
    tangents = []
    for i in range(m):
        if i == 0:
            t = sub(path[1], path[0])
        elif i == m - 1:
            t = sub(path[-1], path[-2])
        else:
            t = add(unit(sub(path[i], path[i - 1])), unit(sub(path[i + 1], path[i])))
        tangents.append(unit(t))
    t0 = tangents[0]
    if first_normal is None:
        helper = (1.0, 0.0, 0.0) if abs(t0[0]) < 0.9 else (0.0, 1.0, 0.0)
    else:
        helper = first_normal
    nrm = unit(sub(helper, scale(t0, dot(helper, t0))))
    verts, rings = [], []
    for i in range(m):
        t = tangents[i]
        nrm = unit(sub(nrm, scale(t, dot(nrm, t))))
        bin_ = cross(t, nrm)
        ring = []
        for j in range(n):
            th = 2.0 * math.pi * j / n
            off = add(scale(nrm, radii[i] * math.cos(th)), scale(bin_, radii[i] * math.sin(th)))
            verts.append(add(path[i], off))
            ring.append(len(verts) - 1)
        rings.append(ring)
    tris = []
    for i in range(m - 1):
        for j in range(n):
            j1 = (j + 1) % n
            a, b, c, d = rings[i][j], rings[i][j1], rings[i + 1][j1], rings[i + 1][j]
            tris += [(a, b, c), (a, c, d)]
    verts.append(path[0])
    c0 = len(verts) - 1
    verts.append(path[-1])
    c1 = len(verts) - 1
    for j in range(n):
        j1 = (j + 1) % n
        tris.append((c0, rings[0][j1], rings[0][j]))
        tris.append((c1, rings[-1][j], rings[-1][j1]))
    return Part(verts, tris)


def cylinder_z(cx, cy, z0, z1, r, n=24):
    """Upright cylinder; n divisible by 4 so the bounding box is exact."""
    return transformed(revolve([(0.0, 0.0), (r, 0.0), (r, z1 - z0), (0.0, z1 - z0)], n),
                       trans(cx, cy, z0))


def arc(center, a, b, phi0, phi1, steps, plane):
    """Points of an elliptic arc. plane 'yz': (x, y, z) = (cx, cy + a cos, cz + b sin);
    plane 'xz': (cx + a cos, cy, cz + b sin)."""
    pts = []
    for k in range(steps + 1):
        phi = phi0 + (phi1 - phi0) * k / steps
        if plane == "yz":
            pts.append((center[0], center[1] + a * math.cos(phi), center[2] + b * math.sin(phi)))
        else:
            pts.append((center[0] + a * math.cos(phi), center[1], center[2] + b * math.sin(phi)))
    return pts

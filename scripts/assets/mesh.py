"""Closed, outward-wound triangle parts and the meshes (unions of parts) made of them."""
from .linalg import cross, dot



class Part:
    """One closed triangle surface: vertices (tuples) and triangles (index triples)."""

    def __init__(self, verts, tris):
        self.v = list(verts)
        self.t = list(tris)

    def signed_volume(self):
        vol = 0.0
        for a, b, c in self.t:
            vol += dot(self.v[a], cross(self.v[b], self.v[c])) / 6.0
        return vol

    def check_closed(self, name):
        edges = {}
        for a, b, c in self.t:
            for e in ((a, b), (b, c), (c, a)):
                edges[e] = edges.get(e, 0) + 1
        for (a, b), n in edges.items():
            if n != 1 or edges.get((b, a), 0) != 1:
                raise RuntimeError(f"{name}: part is not closed and consistently wound")

    def oriented(self, name):
        self.check_closed(name)
        vol = self.signed_volume()
        if abs(vol) < 1e-12:
            raise RuntimeError(f"{name}: degenerate part")
        if vol < 0:
            self.t = [(a, c, b) for a, b, c in self.t]
        return self


class Mesh:
    def __init__(self, name):
        self.name = name
        self.v = []
        self.t = []
        self.parts = 0

    def add(self, part):
        part.oriented(f"{self.name} part {self.parts}")
        off = len(self.v)
        self.v.extend(part.v)
        self.t.extend((a + off, b + off, c + off) for a, b, c in part.t)
        self.parts += 1

    def bounds(self):
        lo = tuple(min(p[i] for p in self.v) for i in range(3))
        hi = tuple(max(p[i] for p in self.v) for i in range(3))
        return lo, hi

    def volume_and_centroid(self):
        vol = 0.0
        c = [0.0, 0.0, 0.0]
        for a, b, cc in self.t:
            pa, pb, pc = self.v[a], self.v[b], self.v[cc]
            v6 = dot(pa, cross(pb, pc)) / 6.0
            vol += v6
            for i in range(3):
                c[i] += v6 * (pa[i] + pb[i] + pc[i]) / 4.0
        return vol, tuple(ci / vol for ci in c)

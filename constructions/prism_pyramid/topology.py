"""The names of ``prism-pyramid-intersection``: the solids' edges and faces, and the order of the
points of the penetration line (pure combinatorics, no geometry: shared by the drawing and the
analytic solution).

The pyramid has the apex V and the base ABC on the ground; the prism stands on the ground on
DEF, its top D₁E₁F₁. A point of the penetration line is named by the edge that pierces a face:

- ``("VA", "DE")``: the pyramid's lateral edge VA pierces the prism's wall DE;
- ``("AB", "DE")``: the pyramid's base edge AB crosses the wall DE on the ground;
- ``("D", "VAB")``: the prism's vertical edge through D pierces the pyramid's face VAB.

Two points are joined when they lie on one wall of the prism and one lateral face of the
pyramid: the part of the penetration line between them is where that face and that wall meet.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from itertools import pairwise

Key = tuple[str, str]

BASE = ("A", "B", "C")
PRISM = ("D", "E", "F")
LATERAL = ("VA", "VB", "VC")
BASE_EDGES = ("AB", "BC", "CA")
FACES = ("VAB", "VBC", "VCA")
WALLS = ("DE", "EF", "FD")
VERTICALS = ("D", "E", "F")


def faces_of(key: Key) -> tuple[frozenset[str], frozenset[str]]:
    """The pyramid's lateral faces and the prism's walls the point ``key`` lies on."""
    edge, face = key
    if edge in LATERAL:
        x = edge[1]
        return frozenset(f for f in FACES if x in f), frozenset((face,))
    if edge in BASE_EDGES:
        return frozenset(("V" + edge,)), frozenset((face,))
    return frozenset((face,)), frozenset(w for w in WALLS if edge in w)


def neighbours(key: Key, keys: Iterable[Key]) -> list[Key]:
    """The points joined to ``key``: on one lateral face and one wall with it."""
    f1, w1 = faces_of(key)
    out = []
    for other in keys:
        if other == key:
            continue
        f2, w2 = faces_of(other)
        if f1 & f2 and w1 & w2:
            out.append(other)
    return sorted(out)


def chains(keys: Sequence[Key]) -> list[list[Key]]:
    """The penetration line's pieces as point sequences: open chains first (from their first end
    in sorted order), then closed loops (from their smallest point, towards its smaller
    neighbour; the first point is not repeated). Raises ``ValueError`` when a point has more
    than two neighbours (the solids are not in general position)."""
    left = sorted(set(keys))
    adj = {k: neighbours(k, left) for k in left}
    for k, n in adj.items():
        if len(n) > 2:
            raise ValueError(f"point {k} of the penetration line has {len(n)} neighbours")
    out: list[list[Key]] = []
    for want_end in (True, False):
        while True:
            starts = [k for k in left if (len(adj[k]) < 2) == want_end]
            if not starts:
                break
            chain = [starts[0]]
            left.remove(starts[0])
            while True:
                nxt = [k for k in adj[chain[-1]] if k in left]
                if not nxt:
                    break
                chain.append(nxt[0])
                left.remove(nxt[0])
            out.append(chain)
    return out


def segments(chain_list: Sequence[Sequence[Key]]) -> list[tuple[Key, Key]]:
    """The joined pairs of every chain, closing each loop."""
    out: list[tuple[Key, Key]] = []
    for chain in chain_list:
        out.extend(pairwise(chain))
        if len(chain) > 2 and chain[0] in neighbours(chain[-1], chain):
            out.append((chain[-1], chain[0]))
    return out

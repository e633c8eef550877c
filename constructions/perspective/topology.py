"""The house's names and how its faces and edges hang together (no numbers): shared by the
drawing, which draws the edges, and by the analytic solution and its tests."""

from __future__ import annotations

#: the corners in drawing order: the base ABCD, the eaves A₁B₁C₁D₁ above them, the ridge's ends
NAMES = ("A", "B", "C", "D", "A1", "B1", "C1", "D1", "E", "F")

#: the faces of the house (outer boundary, vertices in order): the walls (the gable walls DA and
#: BC pentagons), the bottom, the roof faces over AB ("roofAB") and over CD ("roofCD")
FACES: dict[str, tuple[str, ...]] = {
    "AB": ("A", "B", "B1", "A1"),
    "BC": ("B", "C", "C1", "F", "B1"),
    "CD": ("C", "D", "D1", "C1"),
    "DA": ("D", "A", "A1", "E", "D1"),
    "bottom": ("A", "B", "C", "D"),
    "roofAB": ("A1", "B1", "F", "E"),
    "roofCD": ("D1", "C1", "F", "E"),
}


def _adjacent(face: tuple[str, ...], a: str, b: str) -> bool:
    """Whether a and b follow each other round the face (an edge of it, not a diagonal)."""
    i, j = face.index(a), face.index(b)
    return (i - j) % len(face) in (1, len(face) - 1)


def _faces_of(a: str, b: str) -> tuple[str, str]:
    two = [f for f, vs in FACES.items() if a in vs and b in vs and _adjacent(vs, a, b)]
    assert len(two) == 2, (a, b, two)
    return two[0], two[1]


#: the edges of the house, each with the two faces it bounds: the base, the verticals, the
#: eaves, the gables' sloping edges, the ridge
EDGES: tuple[tuple[str, str, tuple[str, str]], ...] = tuple(
    (a, b, _faces_of(a, b))
    for a, b in (
        *(("A", "B"), ("B", "C"), ("C", "D"), ("D", "A")),
        *(("A", "A1"), ("B", "B1"), ("C", "C1"), ("D", "D1")),
        *(("A1", "B1"), ("D1", "C1")),
        *(("A1", "E"), ("D1", "E"), ("B1", "F"), ("C1", "F")),
        ("E", "F"),
    )
)

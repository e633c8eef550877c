"""``cylinders-intersection``: a vertical cylinder of revolution and a horizontal frontal one, their
curve of intersection by auxiliary frontal planes (parallel to both axes), with visibility
(:mod:`.construction`; exact points in :mod:`.analytic`)."""

from constructions.cylinders_intersection import params
from constructions.protocol import Construction, Layout, Result, lazy

CYLINDERS_INTERSECTION = Construction.from_package(
    __name__,
    table=lazy("constructions.cylinders_intersection.analytic:table"),
    layout=Layout(sheet="A3", table_w=112.0),
    results=tuple(
        Result(f"P{k}.{axis}", label=f"{axis}_P{k}")
        for k in range(1, params.MAX_PLANES + 1)
        for axis in "XYZ"
    ),
    title="Intersection of two cylinders of revolution",
    source="Monge, Géométrie descriptive (1799), III: Des intersections des surfaces courbes",
)

CONSTRUCTIONS = (CYLINDERS_INTERSECTION,)

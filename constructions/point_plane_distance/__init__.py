"""``point-plane-distance``: the perpendicular from a point to a plane given by three points,
by a horizontal and a frontal of the plane; its foot by a projecting plane; the true distance."""

from constructions.protocol import Construction, Layout, Result, point_results

POINT_PLANE_DISTANCE = Construction.from_package(
    __name__,
    layout=Layout(sheet="A3", table_w=112.0),
    results=(
        Result("distance", label="|PF|"),
        *point_results("F"),
    ),
    title="Distance from a point to a plane",
    source="Monge, Géométrie descriptive (1799), § 27: the perpendicular to a plane",
    steps_text=(
        "Draw a horizontal h and a frontal f of the plane ABC.",
        "Draw the perpendicular n from P: n′ ⊥ h′, n″ ⊥ f″.",
        "Find its foot F by a projecting plane through n.",
        "Find the true length of PF.",
    ),
)

CONSTRUCTIONS = (POINT_PLANE_DISTANCE,)

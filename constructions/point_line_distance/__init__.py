"""``point-line-distance``: the distance from a point to a line, by the plane through the point
perpendicular to the line, its piercing point and the true length."""

from constructions.protocol import Construction, Layout, Result, point_results

POINT_LINE_DISTANCE = Construction.from_package(
    __name__,
    layout=Layout(sheet="A3", table_w=112.0),
    results=(
        Result("distance", label="|PF|"),
        *point_results("F"),
    ),
    title="Distance from a point to a line",
    source="Monge, Géométrie descriptive (1799), §§ 27–28: the plane perpendicular to a line",
    steps_text=(
        "Draw the plane ρ through P perpendicular to AB by its horizontal h and frontal f through P.",
        "Find the point F where AB pierces ρ.",
        "Find the true length of PF.",
    ),
)

CONSTRUCTIONS = (POINT_LINE_DISTANCE,)

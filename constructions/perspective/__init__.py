"""``perspective``: the perspective of a house (a box with a gable roof) by visual rays through
the station point onto a frontal picture plane, with the principal point, the horizon and the
vanishing points, those of the roof's sloping edges on the vertical through V₂
(:mod:`.construction`), against the exact central projection (:mod:`.analytic`)."""

from constructions.protocol import Construction, Layout, Result

_CORNERS = ("a", "b", "c", "d", "a1", "b1", "c1", "d1", "e", "f")


def _label(k: str) -> str:
    return k[0] + ("₁" if k.endswith("1") else "")


PERSPECTIVE = Construction.from_package(
    __name__,
    layout=Layout(sheet="A3", table_w=112.0, plan_views=("plan", "perspective")),
    results=(
        # the eaves' corners only by y: the vertical edges stay vertical in the picture (a₁ over a)
        *(
            Result(f"{k}.{c}", label=f"{c}_{{{_label(k)}}}")
            for k in _CORNERS
            for c in "xy"
            if c == "y" or k[-1] != "1"
        ),
        Result("V1.x", label="x_{V1}"),
        Result("V2.x", label="x_{V2}"),
        Result("V3.y", label="y_{V3}"),
        Result("V4.y", label="y_{V4}"),
    ),
    title="Perspective of a house by visual rays",
    source="Hohenberg, Konstruktive Geometrie (1956), §§ 56–58",
    steps_text=(
        "Draw the house in plan and elevation, the station point S and the trace t of the picture plane.",
        "Find the principal point, the horizon and the vanishing points of AB, AD and the roof's slopes.",
        "Set up the picture below the plan: H, the horizon, V1, V2 on it, V3, V4 on the vertical through V2.",
        "Find each corner's image by its visual ray; read its coordinates about H.",
        "Draw the perspective, hidden edges dashed, every edge but the verticals to its vanishing point.",
    ),
)

CONSTRUCTIONS = (PERSPECTIVE,)

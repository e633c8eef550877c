"""``perspective``: the perspective of a box by visual rays through the station point onto a
frontal picture plane, with the principal point, the horizon and the vanishing points
(:mod:`.construction`), against the exact central projection (:mod:`.analytic`)."""

from constructions.protocol import Construction, Layout, Result

_CORNERS = ("a", "b", "c", "d", "a1", "b1", "c1", "d1")


def _label(k: str) -> str:
    return k[0] + ("₁" if k.endswith("1") else "")


PERSPECTIVE = Construction.from_package(
    __name__,
    layout=Layout(sheet="A3", table_w=112.0, plan_views=("plan", "perspective")),
    results=(
        *(Result(f"{k}.{c}", label=f"{c}_{{{_label(k)}}}") for k in _CORNERS for c in "xy"),
        Result("V1.x", label="x_{V1}"),
        Result("V2.x", label="x_{V2}"),
    ),
    title="Perspective of a box by visual rays",
    source="Hohenberg, Konstruktive Geometrie (1956), §§ 56–58",
    steps_text=(
        "Draw the box in plan and elevation, the station point S and the trace t of the picture plane.",
        "Find the principal point H and the horizon; set up the picture below the plan.",
        "Find the vanishing points V1, V2 of the edges AB and AD.",
        "Find each corner's image by its visual ray; read its coordinates about H.",
        "Draw the perspective, hidden edges dashed, the horizontal edges to their vanishing points.",
    ),
)

CONSTRUCTIONS = (PERSPECTIVE,)

"""``true-shape``: the true shape of a triangle by rabatment of its plane about a horizontal
line (:mod:`.construction`), its sides, angles and area against the exact values
(:mod:`.analytic`)."""

from constructions.protocol import Construction, Layout, Result

TRUE_SHAPE = Construction.from_package(
    __name__,
    layout=Layout(sheet="A3", table_w=112.0),
    results=(
        Result("a", label="a = |BC|"),
        Result("b", label="b = |CA|"),
        Result("c", label="c = |AB|"),
        Result("A_deg", "deg", label="angle A"),
        Result("B_deg", "deg", label="angle B"),
        Result("C_deg", "deg", label="angle C"),
        Result("area", label="area", formula="0.5*c*h_c"),
    ),
    title="True shape of a triangle",
    source="Monge, Géométrie descriptive (1799)",
    steps_text=(
        "Draw the plan and the elevation of the triangle ABC.",
        "Draw the horizontal of its plane through the vertex of middle height.",
        "Revolve the plane about it into the horizontal plane; read the sides, the angles and the area.",
    ),
)

CONSTRUCTIONS = (TRUE_SHAPE,)

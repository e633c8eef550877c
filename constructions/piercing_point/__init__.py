"""``piercing-point``: the point where a line pierces the plane of a triangle, by a projecting
plane, and the line's visibility against the triangle in both views (:mod:`.construction`),
against the exact point (:mod:`.analytic`)."""

from constructions.protocol import Construction, Layout, Result

PIERCING_POINT = Construction.from_package(
    __name__,
    layout=Layout(sheet="A3", table_w=112.0),
    results=(Result("I.X", label="X_I"), Result("I.Y", label="Y_I"), Result("I.Z", label="Z_I")),
    title="Piercing point of a line and a plane",
    source="Monge, Géométrie descriptive (1799)",
    steps_text=(
        "Draw the triangle ABC and the points D, E of the line in plan and elevation.",
        "Find where DE pierces the plane ABC with the vertical plane through DE; read its coordinates.",
        "Decide the visibility of DE in each view at a crossing with an edge; dash the hidden parts.",
    ),
)

CONSTRUCTIONS = (PIERCING_POINT,)

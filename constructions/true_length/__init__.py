"""``true-length``: the true length of a segment and its angles with H and V, by revolution about
a vertical axis and by an auxiliary view (:mod:`.construction`), against the exact values
(:mod:`.analytic`)."""

from constructions.protocol import Construction, Layout, Result

TRUE_LENGTH = Construction.from_package(
    __name__,
    layout=Layout(sheet="A3", table_w=112.0),
    results=(
        Result("length_revolution", label="|AB| by revolution"),
        Result("length_aux", label="|AB| by aux. view"),
        Result("alpha_deg", "deg", label="α (with H)"),
        Result("beta_deg", "deg", label="β (with V)"),
    ),
    title="True length and inclinations of a segment",
    source="Monge, Géométrie descriptive (1799)",
    steps_text=(
        "Draw the plan and the elevation of the segment AB.",
        "Revolve AB about the vertical through A until it is frontal; read its true length and α.",
        "Draw an auxiliary view with its fold parallel to A″B″; read the true length again and β.",
    ),
)

CONSTRUCTIONS = (TRUE_LENGTH,)

"""``true-length``: the true length of a segment and its angles with H and V, by revolution about
a vertical axis and by an auxiliary view (:mod:`.construction`), against the exact values
(:mod:`.analytic`)."""

from constructions.protocol import Construction, Layout, Result, lazy
from constructions.true_length import params

TRUE_LENGTH = Construction(
    name=params.NAME,
    description=params.DESCRIPTION,
    specs=params.SPECS,
    draft=lazy("constructions.true_length.construction:draft"),
    solve=lazy("constructions.true_length.analytic:solve"),
    validate=lazy("constructions.true_length.validate:validate"),
    layout=Layout(sheet="A3", table_w=112.0),
    results=(
        Result("length_revolution", label="|AB| by revolution"),
        Result("length_aux", label="|AB| by aux. view"),
        Result("alpha_deg", "deg", label="α (with H)"),
        Result("beta_deg", "deg", label="β (with V)"),
    ),
    sample=lazy("constructions.true_length.sampler:sample"),
    title="True length and inclinations of a segment",
    source="Monge, Géométrie descriptive (1799)",
    steps_text=(
        "Draw the plan and the elevation of the segment AB.",
        "Revolve AB about the vertical through A until it is frontal; read its true length and α.",
        "Draw an auxiliary view with its fold parallel to A″B″; read the true length again and β.",
    ),
)

CONSTRUCTIONS = (TRUE_LENGTH,)

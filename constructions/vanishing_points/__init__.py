"""``vanishing-points``: a photograph's principal point H, principal distance c, tilt and swing
from the vanishing points of three mutually perpendicular directions, drawn with ruler, set
square and compass (:mod:`.construction`), against the exact values (:mod:`.analytic`)."""

from constructions.protocol import Construction, Layout, Result

VANISHING_POINTS = Construction.from_package(
    __name__,
    layout=Layout(sheet="A3", table_w=112.0),
    results=(
        Result("c", label="c"),
        Result("H.x", label="x_H"),
        Result("H.y", label="y_H"),
        Result("tilt_deg", "deg", label="tilt t"),
        Result("swing_deg", "deg", label="swing κ"),
    ),
    title="The camera from three vanishing points",
    source="Hohenberg, Konstruktive Geometrie (1956), § 60",
    steps_text=(
        "Plot the vanishing points V1, V2 (horizontal directions) and V3 (the vertical) and draw the horizon V1V2.",
        "Find the principal point H as the orthocentre of V1V2V3.",
        "Revolve the centre of projection about the horizon onto the circle on V1V2.",
        "Revolve the principal plane about the principal line; read the principal distance c.",
        "Read the tilt at the revolved centre and the swing at H with the protractor.",
    ),
)

CONSTRUCTIONS = (VANISHING_POINTS,)

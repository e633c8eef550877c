"""Hashish & Shebl (1989), "On orientation problems in photogrammetry": the orientation problem of
§3 (analytic, :mod:`.analytic`; graphical, Fig. 5, :mod:`.construction`) and the equations of
transformation of §2.3–2.4 (:mod:`.transform`, analytic only)."""

from constructions.hashish_shebl import params
from constructions.protocol import Construction, Layout, Result, lazy

HASHISH_SHEBL = Construction(
    name=params.NAME,
    description=params.DESCRIPTION,
    specs=params.SPECS,
    draft=lazy("constructions.hashish_shebl.construction:draft"),
    solve=lazy("constructions.hashish_shebl.solver:solve"),
    validate=lazy("constructions.hashish_shebl.validate:validate"),
    table=lazy("constructions.hashish_shebl.solver:table"),
    layout=Layout(
        sheet="A3", table_w=88.0, table_h=61.0, free=True, fit_points=True, scratch=(200.0, 150.0, 150.0)
    ),
    results=(
        Result("c", label="c"),
        Result("P1.X", label="X_P₁"),
        Result("P1.Y", label="Y_P₁"),
        Result("P1.Z", label="Z_P₁"),
        Result("x1", label="x₁"),
        Result("y1", label="y₁"),
        Result("theta_deg", "deg", label="θ", reading="theta"),
    ),
    check=lazy("constructions.hashish_shebl.check:check"),
    sample=lazy("constructions.hashish_shebl.sampler:sample"),
    title="Orientation of a tilted photograph",
    source="Hashish & Shebl (1989), Alexandria Eng. J., §3.2, Fig. 5",
)

TRANSFORM = Construction(
    name=params.TRANSFORM_NAME,
    description=params.TRANSFORM_DESCRIPTION,
    specs=params.TRANSFORM_SPECS,
    solve=lazy("constructions.hashish_shebl.transform:solve"),
    validate=lazy("constructions.hashish_shebl.transform:validate"),
    table=lazy("constructions.hashish_shebl.transform:table"),
    source="Hashish & Shebl (1989), Alexandria Eng. J., §2.3–2.4",
)

CONSTRUCTIONS = (HASHISH_SHEBL, TRANSFORM)

"""Abdel-Messih, "Projective nets corrected for radial distortion": the axes of the map ellipse of
an image circle, steps i)–v) of §III (:mod:`.construction`), the rays, and the nets; analytic in
:mod:`.analytic`, distortion tables in :mod:`.distortion`."""

from constructions.abdel_messih import params, transfer_params
from constructions.params import Spec, each
from constructions.protocol import Construction, Layout, Result, lazy

#: the image pencil whose ray nearest 45° the axes plate drafts (unless ``rays`` is set): a
#: parameter, so that the protocol can name the given θ′ as an element of it
IMAGE_RAYS = Spec(
    "image_rays",
    "floats",
    tuple(float(10 * i) for i in range(36)),
    "image ray angles θ′ at H′ from the y′ axis (the pencil drafted unless rays is set)",
    "deg",
    check=each(360, "°", "angle"),
)

ABDEL_MESSIH = Construction(
    name=params.NAME,
    description=params.DESCRIPTION,
    specs=(*params.SPECS, IMAGE_RAYS),
    draft=lazy("constructions.abdel_messih.construction:draft"),
    solve=lazy("constructions.abdel_messih.solver:solve"),
    validate=lazy("constructions.abdel_messih.validate:validate"),
    table=lazy("constructions.abdel_messih.solver:table"),
    # the axes plate: the side view over the map, full height beside the title block on A2
    layout=Layout(sheet="A2", table_w=130.0, plan_views=("map",), scratch=(200.0, 150.0, 300.0)),
    check=lazy("constructions.abdel_messih.check:check"),
    sample=lazy("constructions.abdel_messih.sampler:sample"),
    title="Axes of the map ellipse of an image circle",
    source="Abdel-Messih, Projective nets, §III, Fig. 2",
)

TRANSFER = Construction(
    name=transfer_params.NAME,
    description=transfer_params.DESCRIPTION,
    specs=transfer_params.SPECS,
    draft=lazy("constructions.abdel_messih.transfer_point:draft"),
    solve=lazy("constructions.abdel_messih.rectify:solve_transfer"),
    validate=lazy("constructions.abdel_messih.validate:validate_transfer"),
    layout=Layout(sheet="A3", table_w=130.0, plan_views=("map",), scratch=(200.0, 150.0, 300.0)),
    results=(Result("x_map", label="x (map cm)"), Result("y_map", label="y (map cm)")),
    sample=transfer_params.sample,
    title="An image point carried over through its net cell",
    source="Abdel-Messih, Projective nets, §I, §III",
)

CONSTRUCTIONS = (ABDEL_MESSIH, TRANSFER)

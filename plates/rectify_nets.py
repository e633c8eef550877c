"""The camera and the nets of ``monge rectify abdel-messih``'s parameters, shared by the command
(:mod:`plates.rectify`) and its plate (:mod:`plates.rectify_plate`)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any


def camera_of(values: Mapping[str, Any]) -> Any:
    from constructions.abdel_messih import rectify as rc
    from constructions.abdel_messih.nets import distortion_table

    c, h, nu = float(values["c"]), float(values["h"]), float(values["nu"])
    return rc.Camera(c, h, nu, distortion_table(values), float(values.get("exaggerate", 1.0)))


def image_rays(values: Mapping[str, Any]) -> list[float]:
    """The nets' image rays θ′: given (``image_rays``), or those of the map rays ``rays``."""
    from constructions.abdel_messih import rectify as rc
    from constructions.abdel_messih.construction import ray_pencil

    pencil = ray_pencil(values)
    if pencil.given == "image":
        return list(pencil.angles)
    return rc.image_angles_of(pencil.angles, float(values["nu"]))


def nets_of(values: Mapping[str, Any]) -> tuple[Any, Any, Any]:
    """The camera and the corrected and uncorrected nets of the parameters."""
    from constructions.abdel_messih import rectify as rc

    cam = camera_of(values)
    rays = image_rays(values)
    return cam, rc.net_of(cam, values["radii"], rays, True), rc.net_of(cam, values["radii"], rays, False)

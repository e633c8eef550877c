"""Plates ``abdel-messih-image-net`` and ``abdel-messih-image-net-overlay``: the image net at 1:1
in the 23 × 23 cm frame (drafted by :func:`constructions.abdel_messih.nets.draft_image_net`),
with its rays table and notes."""

from __future__ import annotations

from typing import Any

from constructions.abdel_messih.nets import FORMAT, IMAGE, NET_LABEL_H, NetRays, draft_image_net, frame_half
from drafting.core.errors import UserError
from drafting.core.record import replace
from drafting.sheet import Scale, Sheet, TitleBlock, default_scale_bar, drawing_area, freetext
from drafting.sheet.plate import Plate, Table, ViewInfo
from drafting.tools.instruments import Drafter
from plates.abdel_messih.shared import (
    NET_MARGIN,
    cm_scale,
    crowded_note,
    largest_fitting,
    outside_note,
    radii_note,
    ray_table,
)


def build_image_net(values: dict[str, Any], sheet: Sheet, scale: Scale | None, title: TitleBlock) -> Plate:
    """Plate ``abdel-messih-image-net``: the image net at 1:1 in the 23 × 23 cm frame.

    The circles r′ about H′ and the rays through H′ at θ′ (``image_rays``, labelled with θ′)
    are the given net, drawn with the compass and the protractor; the rays table lists each θ′
    beside the map angle θ drafted from it through the side view and read
    (:func:`constructions.abdel_messih.scratch.map_angles`). With ``rays`` set (package
    docstring) each ray is instead the image of a map ray θ, its angle θ′ drafted and read
    (:func:`~constructions.abdel_messih.scratch.image_angles`), then laid off at H′.

    ``overlay=true``: the net for printing on film and laying over a 23 × 23 cm contact print. It
    keeps the sheet's frame and title block, which identify the film and lie outside the
    photograph frame (the film is trimmed along it), and the scale bar, which checks the print
    at 100 %; it drops the table, draws the net in thin black lines, adds corner marks for
    trimming, and is always 1:1 (a sheet too small for that is an error). Its plate name is
    ``abdel-messih-image-net-overlay``. The SVG (and PDF) have no background; a PNG keeps its
    transparency only if it is rasterised without the white fill that
    :func:`drafting.render.png.svg_to_png` applies to every plate.

    ``overlay`` is not a key of the solver: :data:`~plates.abdel_messih.shared.SPECS` adds it,
    for a build command that resolves a plate's parameters with its builder module's ``SPECS``.
    """
    overlay = bool(values.get("overlay", False))
    radii = [float(r) for r in values["radii"]]
    rays = NetRays(values)
    images = rays.image
    area = drawing_area(sheet)
    side = FORMAT * 10.0  # model mm
    notes_h = 40.0 if overlay else 72.0
    room_w, room_h = area.w - 2 * NET_MARGIN, area.h - 2 * NET_MARGIN - notes_h
    if overlay and scale is not None and scale.model_per_mm != 1.0:
        raise UserError(f"--scale {scale.text}: the overlay is printed at 1:1; leave --scale out")
    if scale is None:
        scale = largest_fitting(side, side, room_w, room_h)
    if overlay and scale.model_per_mm != 1.0:
        raise UserError(
            f"the overlay is 1:1 and its {side:.0f} mm frame does not fit an {sheet.size} "
            f"{sheet.orientation} sheet; use --sheet A3 --orientation portrait or larger"
        )
    if side / scale.model_per_mm > room_w + 1e-9 or side / scale.model_per_mm > room_h + 1e-9:
        raise UserError(
            f"--scale {scale.text}: the {FORMAT:g} cm frame does not fit the sheet; use --scale auto"
        )
    mm = 10.0 / scale.model_per_mm  # sheet mm per image cm
    centre = (area.x + area.w / 2, area.y + NET_MARGIN + frame_half(mm))
    d = Drafter()
    net = draft_image_net(d, centre, mm, radii, rays, overlay)
    tables: tuple[Table, ...] = ()
    top = net.frame.bottom + NET_MARGIN + 2.0
    if not overlay and len(images) <= 36:
        tables = (ray_table(rays, (area.x + NET_MARGIN, top)),)
    notes_x = area.x + NET_MARGIN
    if tables:
        from drafting.render.scene import table_size

        notes_x = max(area.x + area.w / 2 + 4.0, area.x + NET_MARGIN + table_size(tables[0])[0] + 6.0)
    notes_at = (notes_x, top)
    notes = [
        *_image_notes(values, overlay, scale, rays.given, bool(tables)),
        *outside_note(net.outside),
        *radii_note(radii, len(images)),
        *crowded_note(net.crowded),
    ]
    notes = freetext.wrap(notes, area.right - notes_x - 2.0)
    plate_scale = cm_scale(scale)
    return Plate(
        sheet=sheet,
        title_block=replace(title, title=title.title + (" — overlay for film" if overlay else "")),
        scale=plate_scale,
        steps=d.steps,
        views=(ViewInfo(IMAGE, (net.H1.x, net.H1.y), ("x′:+x", "y′:-y")),),
        tables=tables,
        notes=tuple(notes),
        notes_at=notes_at,
        scale_bar=default_scale_bar(sheet, plate_scale, unit="cm"),
        label_height=NET_LABEL_H,
        name="abdel-messih-image-net-overlay" if overlay else "abdel-messih-image-net",
        transparent=overlay,
    )


def build_image_net_overlay(
    values: dict[str, Any], sheet: Sheet, scale: Scale | None, title: TitleBlock
) -> Plate:
    """``abdel-messih-image-net-overlay``: the image net with ``overlay=true``, for film."""
    return build_image_net({**values, "overlay": True}, sheet, scale, title)


def _image_notes(values: dict[str, Any], overlay: bool, scale: Scale, given: str, table: bool) -> list[str]:
    c, nu, n = values["c"], values["nu"], values["n"]
    lines = [f"Image at {scale.text}, lengths in cm; c = {c:g} cm, ν = {nu:g}°, n = {n:g}."]
    if given == "image" and not table:
        lines += ["Circles: r′ in cm. Rays: θ′ at H′ from y′, given."]
    elif given == "image":
        lines += [
            "Circles: r′ in cm. Rays: θ′ at H′ from y′, given; the map angle θ of each drafted "
            "through the side view (eq. 5) and read with the protractor (table)."
        ]
    else:
        lines += [
            "Circles: r′ in cm. Rays: θ′, the image of the given map ray θ (eq. 5), drafted "
            "through the side view and read with the protractor."
        ]
    if overlay:
        lines = [
            "For printing on film at 100 % (no page scaling): the bar must read 10 cm.",
            "Trim along the corner marks; lay the net on the contact print with",
            "H′ on the principal point and y′ along the principal vertical.",
            *lines,
        ]
    return lines

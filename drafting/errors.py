"""The error hierarchy of Monge.

Every error a user can cause is a :class:`UserError`: the CLI prints its message on one line and
exits with status 2. Geometric failures of a drafting operation are :class:`GeometryError`
subclasses whose message names the elements and values involved.
"""

from __future__ import annotations


class MongeError(Exception):
    """Base of every error Monge raises on purpose."""


class UserError(MongeError):
    """Bad input from the user: reported as one line, exit status 2."""


class ParamError(UserError):
    """A parameter has a value that is not allowed.

    The message names the parameter, the value given, and what is allowed.
    """

    def __init__(self, key: str, value: object, allowed: str) -> None:
        self.key = key
        self.value = value
        self.allowed = allowed
        super().__init__(f"parameter {key}={_show(value)}: {allowed}")


class GeometryError(MongeError, ArithmeticError):
    """A drafting operation cannot be carried out on the given elements."""


class NoIntersection(GeometryError):
    """Two elements do not meet."""


class Parallel(NoIntersection):
    """Two lines (or a line and a plane) are parallel: no proper intersection."""


class Tangent(GeometryError):
    """Two elements touch within tolerance: the intersection is ill-conditioned."""


class ViewMismatch(GeometryError):
    """An operation joins elements of different views (e.g. a plan point to an elevation point)."""


def _show(value: object) -> str:
    if isinstance(value, float):
        return f"{value:g}"
    if isinstance(value, (tuple, list)):
        return ",".join(_show(v) for v in value)
    return str(value)

"""Errors raised for bad input, each naming the field and the reason."""

from __future__ import annotations

from collections.abc import Container, Mapping, Sequence
from typing import Any


class InputError(ValueError):
    """Input that cannot be planned with.

    Parameters
    ----------
    field : str
        Dotted name of the offending field, e.g. ``"mps[3].normal"``.
    reason : str
        Why the value was refused, readable by a metrology engineer.
    """

    def __init__(self, field: str, reason: str) -> None:
        super().__init__(f"{field}: {reason}")
        self.field = field
        self.reason = reason

    def __reduce__(self) -> tuple[type[InputError], tuple[str, str], dict[str, Any]]:
        """Pickled with its field and reason (it crosses process boundaries), and its
        notes (where in another process it was raised)."""
        return type(self), (self.field, self.reason), dict(vars(self))


class PlanningError(RuntimeError):
    """Valid input for which the planner cannot give a program it has verified safe."""


def first_error(errors: Sequence[Mapping[str, Any]], skip: Container[object] = ()) -> tuple[str,
                                                                                             str]:
    """The dotted field name and the reason of the first of a validation's errors.

    Parameters
    ----------
    errors : sequence of mapping
        pydantic's ``ValidationError.errors()`` (each with ``loc`` and ``msg``).
    skip : container
        Location parts left out of the name (FastAPI's ``"body"``).

    Returns
    -------
    field : str
        E.g. ``"probe.stylus_length"``; empty when the error is about the whole value.
    reason : str
        The message without pydantic's ``"Value error, "`` prefix.

    Examples
    --------
    >>> first_error([{"loc": ("body", "points", 0, "x"), "msg": "Value error, not finite"}],
    ...             skip={"body"})
    ('points.0.x', 'not finite')
    """
    err = errors[0]
    # a union's member is named in the location ("function-after[_check(), CellConfig]",
    # "literal['two-arms']"): the user wrote no such field
    field = ".".join(str(x) for x in err["loc"]
                     if x not in skip and not (isinstance(x, str) and "[" in x))
    return field, str(err["msg"]).removeprefix("Value error, ")

"""Errors raised for bad input, each naming the field and the reason."""

from __future__ import annotations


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

"""What the verifier finds: each contact, and its report on a whole plan."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

MIN_STEP = 0.05
"""mm: the shortest advance; a clearance is certified to within this."""


@dataclass(frozen=True)
class Contact:
    """Where a part came closer to the body than its clearance.

    Attributes
    ----------
    move : int
        Index in the plan's moves.
    kind : str
        The move's kind.
    mp : str or None
    part : str
    distance : float
        The part's distance from the body there (0: touching or inside), mm.
    clearance : float
        What it should keep, mm.
    tip : (x, y, z)
        Where the tip centre was.
    against : {"body", "keep-out", "opening", "fixture"}
        What it came too close to: the body, the plane of the machine's keep-out (in a
        cell, the other machine's side; ``distance`` is then to that plane, negative when
        the part reaches across it), the rims and wall of the hole or slot it measures, or
        a fixture part or the table.
    obstacle : str
        With ``against = "fixture"``: the fixture part's name, or ``"table"``.
    """

    move: int
    kind: str
    mp: str | None
    part: str
    distance: float
    clearance: float
    tip: tuple[float, float, float]
    against: str = "body"
    obstacle: str = ""


@dataclass
class Verification:
    """The verifier's report on one plan.

    Attributes
    ----------
    moves : int
        Moves replayed.
    contacts : list of Contact
        The first contact of each move that has one.
    min_distance : dict
        Part name to move kind to the least distance measured (mm).
    exempt : list of str
        What was not checked, in words.
    seconds : float
    keep_out_distance : dict
        Part name to the least distance it kept from the keep-out's plane on any move,
        every part on every move (mm; empty without a keep-out).
    rim_distance : dict
        Hole, thread and slot MP id to the least distance the stem kept from the rims and
        wall of its opening on the MP's measuring moves (mm; certified to within
        :data:`planner.verify.openings.EPS`; empty with ``openings = "ignored"``).
    fixture_distance : dict
        Part name to the least distance it kept from the fixture and the table on any move,
        every part on every move, no exemption (mm; empty without a fixture).
    """

    moves: int = 0
    contacts: list[Contact] = field(default_factory=list)
    min_distance: dict[str, dict[str, float]] = field(default_factory=dict)
    exempt: list[str] = field(default_factory=list)
    seconds: float = 0.0
    keep_out_distance: dict[str, float] = field(default_factory=dict)
    rim_distance: dict[str, float] = field(default_factory=dict)
    fixture_distance: dict[str, float] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        """True when no part came closer than its clearance on any move."""
        return not self.contacts

    def to_dict(self) -> dict[str, Any]:
        """Plain data for JSON."""
        return {"moves": self.moves,
                "contacts": [{**vars(c), "tip": list(c.tip)} for c in self.contacts],
                "min_distance": self.min_distance, "exempt": self.exempt,
                "seconds": self.seconds, "min_step": MIN_STEP,
                "keep_out_distance": self.keep_out_distance,
                "rim_distance": self.rim_distance,
                "fixture_distance": self.fixture_distance}

    def summary(self) -> str:
        """A few lines: contacts by move kind and part, least distance of each part."""
        lines = [f"verifier: {self.moves} moves replayed with the whole probe assembly, "
                 f"{len(self.contacts)} with a contact"]
        counts: dict[tuple[str, str], int] = {}
        for c in self.contacts:
            counts[(c.kind, c.part)] = counts.get((c.kind, c.part), 0) + 1
        for (kind, part), n in sorted(counts.items()):
            lines.append(f"  {n} {kind} moves: {part} closer than its clearance")
        hit = sorted({c.obstacle for c in self.contacts if c.against == "fixture"})
        if hit:
            lines.append(f"  fixture parts met: {', '.join(hit)}")
        for part, kinds in self.min_distance.items():
            least = min(kinds.values())
            lines.append(f"  {part:10s} least distance {least:8.2f} mm")
        for part, d in self.keep_out_distance.items():
            lines.append(f"  {part:10s} least distance from the keep-out plane {d:8.2f} mm")
        for part, d in self.fixture_distance.items():
            lines.append(f"  {part:10s} least distance from the fixture and table {d:8.2f} mm")
        if self.rim_distance:
            worst = sorted(self.rim_distance.items(), key=lambda item: item[1])[:5]
            lines.append(f"  stem from the rims of {len(self.rim_distance)} holes and slots, "
                         "the least: " + ", ".join(f"{mp} {d:.2f} mm" for mp, d in worst))
        return "\n".join(lines)

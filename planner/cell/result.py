"""A cell's result: every split tried, the one kept, and each machine's plan of it."""

from __future__ import annotations

import html
from collections.abc import Mapping
from dataclasses import asdict, dataclass, field
from typing import TYPE_CHECKING, Any

from planner.config import CellConfig, PlanConfig
from planner.errors import InputError
from planner.pipeline.kinds import JsonFile, ResultKind
from planner.pipeline.result import PlanResult
from planner.points import MPSet
from planner.region import Region
from planner.report.html import html_page, report_sections

if TYPE_CHECKING:
    from planner.geometry.body import Body
    from planner.geometry.scene import Scene
    from planner.io.dmis import DmisOptions
    from planner.report.pictures import View

COLOURS = ("#1b4f72", "#b9770e")
"""Each machine's path colour, in the cell's order (pictures, report, 3D view)."""


class IdleMachineError(LookupError):
    """A cell's machine has no program: no MP lies on its side of the plane."""


@dataclass(frozen=True)
class MachinePlan:
    """One machine's share of a cell's split.

    Attributes
    ----------
    name : str
    config : PlanConfig
        What it was planned with (its machine, home and keep-out).
    mp_ids : list of str
        The MPs on its side, in the MP set's order.
    result : PlanResult or None
        None when no MP is on its side (or, read back, for a split not kept).

    total_time : float
        Its program's time, s (0 without MPs).
    measured : int
        MPs its program measures.
    planned : (float, float), optional
        When its planning started and ended (Unix time, s): a split's two machines are
        planned at the same time where the cores allow (:mod:`planner.cell.arms`).
    """

    name: str
    config: PlanConfig
    mp_ids: list[str]
    result: PlanResult | None
    total_time: float = 0.0
    measured: int = 0
    planned: tuple[float, float] | None = None

    @classmethod
    def of(cls, name: str, config: PlanConfig, mp_ids: list[str],
           result: PlanResult | None,
           planned: tuple[float, float] | None = None) -> MachinePlan:
        """With its time and count taken from ``result``."""
        if result is None:
            return cls(name, config, mp_ids, None, planned=planned)
        s = result.plan.summary
        return cls(name, config, mp_ids, result, s.total_time, s.measured, planned)

    @property
    def inaccessible(self) -> dict[str, str]:
        """MPs on its side it leaves out, with the reasons."""
        return dict(self.result.plan.summary.inaccessible) if self.result is not None else {}

    def mps(self, mps: MPSet) -> MPSet | None:
        """Its MPs out of the cell's set (None without any)."""
        keep = set(self.mp_ids)
        return MPSet([m for m in mps if m.id in keep]) if keep else None

    def to_dict(self) -> dict[str, Any]:
        """Plain data for JSON (plan.json's ``machines``)."""
        r = self.result
        verification = r.verification if r is not None else {}
        return {"name": self.name, "total_time": self.total_time, "measured": self.measured,
                "inaccessible": self.inaccessible, "mp_ids": self.mp_ids,
                "summary": asdict(r.plan.summary) if r is not None else None,
                "home": list(self.config.home), "home_angles": list(self.config.home_angles),
                "config": self.config.model_dump(mode="json"),
                "keep_out_distance": verification.get("keep_out_distance", {}),
                "planned": list(self.planned) if self.planned is not None else None,
                "result": r.to_dict() if r is not None else None}

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> MachinePlan:
        """The inverse of :meth:`to_dict`."""
        result = data.get("result")
        return cls.of(data["name"], PlanConfig.from_dict(data["config"]),
                      list(data["mp_ids"]),
                      PlanResult.from_dict(result) if result is not None else None,
                      _planned(data.get("planned")))


@dataclass(frozen=True)
class CellTrial:
    """One split of the MPs: the plane's offset and both machines' plans."""

    offset: float
    machines: tuple[MachinePlan, MachinePlan]

    @property
    def makespan(self) -> float:
        """The longer program's time, s."""
        return max(m.total_time for m in self.machines)

    @property
    def measured(self) -> int:
        """MPs the two programs measure."""
        return sum(m.measured for m in self.machines)

    @property
    def difference(self) -> float:
        """First machine's time minus the second's, s."""
        return self.machines[0].total_time - self.machines[1].total_time

    def to_dict(self) -> dict[str, Any]:
        """The split without the plans: offset, each machine's time and MPs, makespan."""
        return {"offset": self.offset, "makespan": self.makespan,
                "machines": [{"name": m.name, "total_time": m.total_time,
                              "measured": m.measured,
                              "planned": list(m.planned) if m.planned else None}
                             for m in self.machines]}


@dataclass(frozen=True)
class CellResult(JsonFile):
    """A cell's plans: every split tried, and the one kept.

    Attributes
    ----------
    cell : CellConfig
        With its machines placed.
    trials : list of CellTrial
        In the order tried; the first is the split at ``cell.plane_offset``.
    kept : int
        Index of the kept trial: the least makespan among those measuring the most MPs.
    stage_seconds : dict
        Wall time of each split planned, of finding the plane's range, and in all.
    movable : list of float or None
        Where the balancing could put the plane without losing an MP
        (:func:`planner.cell.reach.movable_offsets`); None when it did not look.
    notes : list of str
        What stopped the balancing early, if anything did.
    arm_distance : dict or None
        The verifier's least distance between the kept programs over every pair of their
        poses (:class:`planner.verify.separation.Separation` as data: ``distance`` mm,
        ``solids``); None when not measured.
    """

    cell: CellConfig
    trials: list[CellTrial]
    kept: int
    stage_seconds: dict[str, float]
    movable: list[float] | None = None
    notes: list[str] = field(default_factory=list)
    arm_distance: dict[str, Any] | None = None

    @property
    def machines(self) -> tuple[MachinePlan, MachinePlan]:
        """The kept split's machine plans."""
        return self.trials[self.kept].machines

    @property
    def makespan(self) -> float:
        """The kept split's makespan, s."""
        return self.trials[self.kept].makespan

    @property
    def offset(self) -> float:
        """The kept plane's offset, mm."""
        return self.trials[self.kept].offset

    @property
    def plane_split_makespan(self) -> float:
        """The makespan of the split at ``cell.plane_offset`` (the paper's rule), s."""
        return self.trials[0].makespan

    def machine(self, name: str) -> MachinePlan:
        """The kept plan of the machine called ``name``.

        Raises
        ------
        KeyError
            Naming the machines there are.
        """
        for m in self.machines:
            if m.name == name:
                return m
        raise KeyError(f"no machine {name!r} in this cell (it has "
                       f"{', '.join(m.name for m in self.machines)})")

    def to_dict(self) -> dict[str, Any]:
        """Plain data for JSON (the cell's plan.json)."""
        return {"kind": self.kind.value, "makespan": self.makespan,
                "sum_of_times": sum(m.total_time for m in self.machines),
                "plane": {"normal": list(self.cell.unit_normal), "offset": self.offset,
                          "gap": self.cell.plane_gap},
                "split": self.cell.split, "plane_split_makespan": self.plane_split_makespan,
                "trials": [t.to_dict() for t in self.trials], "kept": self.kept,
                "machines": [m.to_dict() for m in self.machines],
                "cell": self.cell.model_dump(mode="json"),
                "movable": list(self.movable) if self.movable is not None else None,
                "notes": self.notes, "arm_distance": self.arm_distance,
                "stage_seconds": self.stage_seconds}

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> CellResult:
        """The kept split of :meth:`to_dict` (the other trials keep only their figures)."""
        cell = CellConfig.model_validate(data["cell"])
        kept = MachinePlan.from_dict(data["machines"][0]), MachinePlan.from_dict(
            data["machines"][1])
        trials = [CellTrial(float(t["offset"]), kept) if k == data["kept"] else
                  _figures_only(t, kept) for k, t in enumerate(data["trials"])]
        movable = data.get("movable")
        return cls(cell, trials, int(data["kept"]), dict(data["stage_seconds"]),
                   [float(x) for x in movable] if movable is not None else None,
                   list(data.get("notes", [])), data.get("arm_distance"))

    kind = ResultKind.CELL

    def program(self, mps: MPSet, config: PlanConfig, machine: str | None = None,
                options: DmisOptions | None = None) -> str:
        """The DMIS program of the machine called ``machine`` (its own home, head and MPs;
        ``config`` is the cell's: each machine's own is in its plan).

        Raises
        ------
        InputError
            When ``machine`` is None (field ``machine``, naming the machines).
        KeyError
            When the cell has no such machine, naming those it has.
        IdleMachineError
            When the machine measures nothing (no MP on its side).
        """
        from planner.io.dmis import DmisOptions, write_dmis
        if machine is None:
            names = ", ".join(m.name for m in self.machines)
            raise InputError("machine", f"this plans a cell of machines {names}: name one")
        m = self.machine(machine)
        own = m.mps(mps)
        if m.result is None or own is None:
            raise IdleMachineError(f"machine {machine!r} has no program: no MP is on its "
                                   f"side of the plane")
        base = options or DmisOptions()
        named = DmisOptions(**{**vars(base), "program_name": f"{base.program_name}_{machine}"})
        return write_dmis(m.result.plan, own, m.config, named, m.result.scene)

    def programs(self, mps: MPSet, config: PlanConfig,
                 options: DmisOptions | None = None) -> dict[str, str]:
        """Every machine's program as ``<name>.dms`` (machines without MPs have none)."""
        return {f"{m.name}.dms": self.program(mps, config, m.name, options)
                for m in self.machines if m.result is not None}

    def report(self, body: Body | Scene, mps: MPSet,
               title: str = "probepath cell plan") -> str:
        """One page: the makespan, the splits tried, the separation, then each machine's
        own report (:func:`cell_report_html`)."""
        return cell_report_html(self, body, mps, title=title)

    def paths(self) -> list[tuple[str, Any, str]]:
        """(machine, plan, colour) of every machine with a program."""
        return [(m.name, m.result.plan, c) for m, c in zip(self.machines, COLOURS, strict=False)
                if m.result is not None]

    def picture(self, body: Body | Scene, mps: MPSet, view: View = "side") -> bytes:
        """The body, MPs and both machines' paths from a standard view, as PNG."""
        from planner.report.pictures import render
        return render(body, mps, None, view, paths=self.paths())

    def scene_data(self, body: Body | Scene, mps: MPSet) -> dict[str, Any]:
        """What the 3D view draws: both machines' paths in their colours."""
        from planner.report.scene import scene_data
        return scene_data(body, mps, None, paths=self.paths())

    def figures(self) -> dict[str, Any]:
        """The makespan, the plane, the splits tried, and each machine's Table 4."""
        data = self.to_dict()
        return {"makespan": self.makespan, "plane_split_makespan": self.plane_split_makespan,
                "plane": data["plane"], "split": data["split"], "trials": data["trials"],
                "machines": [{"name": m.name, "total_time": m.total_time,
                              "measured": m.measured, "inaccessible": m.inaccessible,
                              "summary": d["summary"], "comparison": [
                                  {"metric": k, "baseline": b, "optimised": o,
                                   "change_percent": r}
                                  for k, b, o, r in m.result.comparison()]
                              if m.result is not None else []}
                             for m, d in zip(self.machines, data["machines"], strict=True)],
                "stage_seconds": self.stage_seconds}

    def summary(self) -> str:
        """The makespan, the split, how the machines keep apart, and each machine's
        Table 4."""
        n = self.cell.unit_normal
        lines = [f"cell of {len(self.machines)} machines: makespan {self.makespan:.1f} s "
                 f"(sum of the programs {sum(m.total_time for m in self.machines):.1f} s)",
                 f"separating plane: normal ({n[0]:.3f}, {n[1]:.3f}, {n[2]:.3f}), offset "
                 f"{self.offset:.1f} mm, gap {self.cell.plane_gap:.1f} mm; split "
                 f"{self.cell.split}: the paper's split at {self.trials[0].offset:.1f} mm "
                 f"gives {self.plane_split_makespan:.1f} s"]
        if self.movable is not None:
            lines.append(f"  {len(self.movable)} places for the plane leave no MP out, from "
                         f"{min(self.movable):.1f} to {max(self.movable):.1f} mm")
        for t in self.trials:
            times = ", ".join(f"{m.name} {m.total_time:.1f} s ({m.measured} MPs)"
                              for m in t.machines)
            lines.append(f"  plane at {t.offset:8.1f} mm: {times}; makespan "
                         f"{t.makespan:.1f} s")
        lines.extend(f"  {note}" for note in self.notes)
        lines.append(self.separation())
        if self.arm_distance is not None:
            lines.append(f"the two programs (the verifier's sweep of every part on every "
                         f"move): at least {self.arm_distance['distance']:.1f} mm apart at "
                         f"every pair of poses (cell.arm_gap {self.cell.arm_gap:g} mm)")
            near = self.arm_distance.get("near")
            if near:
                lines.append("  nearest: " + " and ".join(
                    f"{n['program']}'s {n['part']} ({n['kind']}"
                    + (f" of {n['mp']})" if n["mp"] else ")") for n in near))
        for m in self.machines:
            lines.append("")
            lines.append(f"== {m.name}: {m.total_time:.1f} s, {m.measured} MPs measured, "
                         f"{len(m.inaccessible)} left out")
            if m.result is not None:
                lines.append(m.result.summary())
        return "\n".join(lines)

    def separation(self) -> str:
        """How far each machine's parts stayed from the plane, as the verifier measured
        (the two swept volumes are at least the sum plus the gap apart)."""
        least = []
        for m in self.machines:
            d = (m.result.verification.get("keep_out_distance", {})
                 if m.result is not None else {})
            least.append(min(d.values()) if d else None)
        if any(d is None for d in least):
            return "separation: not verified for every machine"
        kept = ", ".join(f"{m.name} keeps {d:.1f} mm"
                         for m, d in zip(self.machines, least, strict=True))
        if any(isinstance(m.config.machine.keep_out, Region) for m in self.machines):
            least_gap = min(self.cell.plane_gap, self.cell.arm_gap)
            return (f"separation (verifier): {kept} from its region (the plane's gap and the "
                    f"far arm's reach across the body): the swept volumes stay at least "
                    f"{least_gap:.1f} mm apart")
        apart = sum(d for d in least if d is not None) + self.cell.plane_gap
        return (f"separation (verifier): {kept} from its side of the gap: the swept volumes "
                f"stay {apart:.1f} mm apart")


def _figures_only(t: Mapping[str, Any], like: tuple[MachinePlan, MachinePlan]) -> CellTrial:
    """A trial rebuilt from its figures (no plans: only the kept split keeps them)."""
    machines = [MachinePlan(m["name"], like[k].config, [], None, float(m["total_time"]),
                            int(m["measured"]),
                            _planned(m.get("planned")))
                for k, m in enumerate(t["machines"])]
    return CellTrial(float(t["offset"]), (machines[0], machines[1]))


def cell_report_html(result: CellResult, body: Body | Scene, mps: MPSet,
                     title: str = "probepath cell plan") -> str:
    """One page: the makespan, the splits tried, the separation, then each machine's own
    report (its Table 4, verification, pictures and MPs left out)."""
    esc = html.escape
    trials = "".join(
        f"<tr><td>{t.offset:+.1f}</td>"
        + "".join(f"<td>{m.total_time:,.1f} ({m.measured})</td>" for m in t.machines)
        + f"<td>{t.makespan:,.1f}</td><td>{'kept' if k == result.kept else ''}</td></tr>"
        for k, t in enumerate(result.trials))
    names = "".join(f"<th>{esc(m.name)}: s (MPs measured)</th>" for m in result.machines)
    sections = []
    for m, colour in zip(result.machines, COLOURS, strict=False):
        own = m.mps(mps)
        if m.result is None or own is None:
            sections.append(f"<h2>{esc(m.name)}</h2><p>No MP on its side of the plane.</p>")
            continue
        inner = report_sections(m.result, body, own, path_colour=colour)
        sections.append(f'<section style="border-left: 6px solid {colour}; '
                        f'padding-left: 1em"><h2>{esc(m.name)}</h2>{inner}</section>')
    total = sum(m.total_time for m in result.machines)
    apart = result.arm_distance
    between = ("The two programs were not measured against each other." if apart is None else
               f"The verifier's sweep of every part of both programs over every move keeps "
               f"them at least {apart['distance']:.1f} mm apart at every pair of poses "
               f"(cell.arm_gap {result.cell.arm_gap:g} mm).")
    return html_page(title, f"""<p>Makespan (the longer program; the two run at the same time)
<b>{result.makespan:,.1f} s</b>; the two programs take {total:,.1f} s together. Split:
{esc(result.cell.split)}; the paper's split at the plane's first offset gives
{result.plane_split_makespan:,.1f} s.</p>
<p>{esc(result.separation())}. {esc(between)}</p>
<table><tr><th>plane offset (mm)</th>{names}<th>makespan (s)</th><th></th></tr>{trials}
</table>
{"".join(sections)}""")


def _planned(value: Any) -> tuple[float, float] | None:
    """A machine's planning interval read back (absent in files written before it)."""
    return (float(value[0]), float(value[1])) if value else None

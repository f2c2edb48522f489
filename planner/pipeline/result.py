"""One machine's plan: the optimised program, the baseline, and how they were found."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from planner.errors import InputError
from planner.paths.assembly import Plan, Summary
from planner.pipeline.kinds import JsonFile, ResultKind
from planner.probe.feature_clearance import worst_features

if TYPE_CHECKING:
    from planner.config import PlanConfig
    from planner.geometry.body import Body
    from planner.geometry.scene import Scene
    from planner.io.dmis import DmisOptions
    from planner.points import MPSet
    from planner.report.pictures import View


@dataclass(frozen=True)
class PlanResult(JsonFile):
    """The optimised plan, the baseline, and how they were found.

    Attributes
    ----------
    plan : Plan
    baseline : Plan
    solver : str
    tour_cost : float
        Transition and rotation time of the optimised tour (the sequencing objective).
    lower_bound : float
        On that objective.
    stage_seconds : dict
        Wall-clock time of each stage.
    matrix_stats : dict
    """

    plan: Plan
    baseline: Plan
    solver: str
    tour_cost: float
    lower_bound: float
    stage_seconds: dict[str, float]
    matrix_stats: dict[str, Any] = field(default_factory=dict)
    solver_comparison: list[dict[str, Any]] = field(default_factory=list)
    """The paper's Table 3 on this matrix, when asked for: solver, cost, runtime,
    iterations and gap to the lower bound."""
    verification: dict[str, Any] = field(default_factory=dict)
    """The independent verifier's report on the optimised plan (see
    :class:`planner.verify.Verification`); empty when it was not run."""
    machine: dict[str, Any] = field(default_factory=dict)
    """The machine model the plan is for (see :func:`planner.machine.describe_machine`)."""
    features: list[dict[str, Any]] = field(default_factory=list)
    """Each measured hole, thread and slot: its tilt and least rim distance (see
    :func:`planner.probe.feature_clearance.feature_report`)."""
    scene: dict[str, Any] = field(default_factory=dict)
    """The fixture parts (name, file digest, triangles, box) and the table the plan was made
    among (see :meth:`planner.geometry.scene.Scene.summary`); empty for a bare body."""

    @property
    def gap(self) -> float:
        """(tour cost - lower bound) / lower bound."""
        return (self.tour_cost - self.lower_bound) / self.lower_bound if self.lower_bound else 0.0

    def comparison(self) -> list[tuple[str, float, float, float]]:
        """Table 4 rows: (label, baseline, optimised, improvement rate in %)."""
        rows = []
        for (label, base), (_, opt) in zip(self.baseline.summary.rows(),
                                           self.plan.summary.rows(), strict=True):
            rate = (opt - base) / base * 100 if base else 0.0
            rows.append((label, float(base), float(opt), rate))
        return rows

    def summary(self) -> str:
        """A readable Table 4 with the improvement rates, gap and stage times."""
        lines = [f"{'':34s}{'baseline':>12s}{'optimised':>12s}{'change':>9s}"]
        for label, base, opt, rate in self.comparison():
            shown = [Summary.format_value(label, v) for v in (base, opt)]
            lines.append(f"{label:34s}{shown[0]:>12s}{shown[1]:>12s}{rate:8.1f}%")
        s = self.plan.summary
        lines.append(f"MPs measured: {s.measured}, inaccessible: {len(s.inaccessible)}")
        lines.extend(f"  {k}: {why}" for k, why in s.inaccessible.items())
        builds = s.build_line()
        if builds:
            lines.append(builds)
        lines.append("baseline: a competent hand program of the same MPs (each MP's closest "
                     "free tip, grouped by tip, nearest-neighbour sweeps)")
        lines.append(f"optimised {s.touch_line()}")
        lines.append(f"baseline  {self.baseline.summary.touch_line()}")
        fixed = self.fixed_orientations()
        if fixed:
            lines.append(fixed)
        line = (f"solver {self.solver}: tour {self.tour_cost:.1f} s, lower bound "
                f"{self.lower_bound:.1f} s, gap {100 * self.gap:.2f}%")
        if self.matrix_stats.get("lower_bound_complete") is False:
            line += (f" (the bound stopped at its time limit after "
                     f"{self.matrix_stats['lower_bound_seconds']:.1f} s, before converging: "
                     "a converged bound is higher, the true gap smaller)")
        lines.append(line)
        if self.verification:
            v = self.verification
            least = {part: min(kinds.values()) for part, kinds in v["min_distance"].items()}
            lines.append(f"verifier: {v['moves']} moves replayed with the whole probe, "
                         f"{len(v['contacts'])} with a contact; least distance (mm) "
                         + ", ".join(f"{p} {d:.1f}" for p, d in least.items()))
        worst = worst_features(self.features)
        if worst:
            lines.append(worst)
        lines.append("stages: " + ", ".join(f"{k} {v:.1f} s" for k, v in
                                            self.stage_seconds.items()))
        return "\n".join(lines)

    def fixed_orientations(self) -> str:
        """The joint orientations against the fixed rule with the same solver and budget, on
        the tip-only matrix (empty when the plan used the fixed rule)."""
        st = self.matrix_stats
        if "tour_cost_fixed_orientations" not in st:
            return ""
        fixed, joint = st["tour_cost_fixed_orientations"], st["tour_cost_joint_orientations"]
        line = (f"orientations chosen with the sequence: tour {joint:.1f} s on the matrix "
                f"against {fixed:.1f} s with each MP's closest free orientation, same solver "
                f"and budget ({joint / fixed:.2f}x)")
        if st.get("joint_lower_bound"):
            # the bound is on the tip-only matrix: set it against the tour on that matrix
            # (realised legs may be shorter where a turn swings the tip on its way)
            bound, on_matrix = st["joint_lower_bound"], st["tour_cost_on_matrix"]
            line += (f"; on the matrix no tour in any of the candidate orientations takes "
                     f"less than {bound:.1f} s (this tour {on_matrix:.1f} s, gap "
                     f"{100 * (on_matrix - bound) / bound:.1f}%)")
        return line

    def to_dict(self) -> dict[str, Any]:
        """Plain data for JSON."""
        return {"kind": self.kind.value,
                "plan": self.plan.to_dict(), "baseline": self.baseline.to_dict(),
                "solver": self.solver, "tour_cost": self.tour_cost,
                "lower_bound": self.lower_bound, "stage_seconds": self.stage_seconds,
                "matrix_stats": self.matrix_stats, "solver_comparison": self.solver_comparison,
                "verification": self.verification, "machine": self.machine,
                "features": self.features, "scene": self.scene}

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> PlanResult:
        """The inverse of :meth:`to_dict`."""
        return cls(Plan.from_dict(data["plan"]), Plan.from_dict(data["baseline"]),
                   data["solver"], data["tour_cost"], data["lower_bound"],
                   dict(data["stage_seconds"]), dict(data["matrix_stats"]),
                   list(data.get("solver_comparison", [])), dict(data.get("verification", {})),
                   dict(data.get("machine", {})), list(data.get("features", [])),
                   dict(data.get("scene", {})))

    kind = ResultKind.MACHINE

    def program(self, mps: MPSet, config: PlanConfig, machine: str | None = None,
                options: DmisOptions | None = None) -> str:
        """The DMIS program (``machine`` must be None: one machine has one program).

        Raises
        ------
        InputError
            When ``machine`` is given.
        """
        from planner.io.dmis import write_dmis
        if machine is not None:
            raise InputError("machine", "this plan is for one machine: leave machine out")
        return write_dmis(self.plan, mps, config, options, self.scene)

    def programs(self, mps: MPSet, config: PlanConfig,
                 options: DmisOptions | None = None) -> dict[str, str]:
        """Every program by its file name: ``program.dms``."""
        return {"program.dms": self.program(mps, config, None, options)}

    def report(self, body: Body | Scene, mps: MPSet, title: str = "probepath plan") -> str:
        """The one-page HTML report (:func:`planner.report.html.report_html`)."""
        from planner.report.html import report_html
        return report_html(self, body, mps, title=title)

    def picture(self, body: Body | Scene, mps: MPSet, view: View = "side") -> bytes:
        """The body, MPs and path from a standard view, as PNG."""
        from planner.report.pictures import render
        return render(body, mps, self.plan, view)

    def scene_data(self, body: Body | Scene, mps: MPSet) -> dict[str, Any]:
        """What the 3D view draws (:func:`planner.report.scene.scene_data`)."""
        from planner.report.scene import scene_data
        return scene_data(body, mps, self.plan)

    def figures(self) -> dict[str, Any]:
        """Table 4 of the plan and the baseline, improvement rates, gap, stage times."""
        data = self.to_dict()
        return {"plan": data["plan"]["summary"], "baseline": data["baseline"]["summary"],
                "comparison": [{"metric": m, "baseline": b, "optimised": o,
                                "change_percent": r} for m, b, o, r in self.comparison()],
                "solver": self.solver, "tour_cost": self.tour_cost,
                "lower_bound": self.lower_bound, "gap": self.gap,
                "stage_seconds": self.stage_seconds}


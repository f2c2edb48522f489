"""A one-page HTML report of a plan: Table 4 against the baseline, the sequencing result,
pictures from standard views and the MPs left out."""

from __future__ import annotations

import base64
import html
from typing import TYPE_CHECKING, Any, Protocol

from planner.geometry.body import Body
from planner.geometry.scene import Scene, as_scene
from planner.paths.assembly import Summary
from planner.points import MPSet
from planner.probe.feature_clearance import worst_features
from planner.report.pictures import VIEWS, View, render

if TYPE_CHECKING:
    from planner.paths.assembly import Plan


class ReportedPlan(Protocol):
    """What the report reads of a plan's result
    (:class:`planner.pipeline.result.PlanResult` has it all)."""

    @property
    def plan(self) -> Plan: ...
    @property
    def baseline(self) -> Plan: ...
    @property
    def solver(self) -> str: ...
    @property
    def tour_cost(self) -> float: ...
    @property
    def lower_bound(self) -> float: ...
    @property
    def gap(self) -> float: ...
    @property
    def stage_seconds(self) -> dict[str, float]: ...
    @property
    def solver_comparison(self) -> list[dict[str, Any]]: ...
    @property
    def verification(self) -> dict[str, Any]: ...
    @property
    def features(self) -> list[dict[str, Any]]: ...
    @property
    def scene(self) -> dict[str, Any]: ...
    def comparison(self) -> list[tuple[str, float, float, float]]: ...
    def fixed_orientations(self) -> str: ...

STYLE = """body { font-family: sans-serif; margin: 2em; color: #222; }
table { border-collapse: collapse; margin: 1em 0; }
td, th { border: 1px solid #bbb; padding: 0.3em 0.7em; text-align: right; }
td:first-child, th:first-child { text-align: left; }
figure { margin: 1em 0; } img { max-width: 100%; border: 1px solid #ddd; }"""


def html_page(title: str, content: str) -> str:
    """One self-contained HTML page: ``title`` as its title and heading, then ``content``."""
    esc = html.escape
    return f"""<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>{esc(title)}</title>
<style>
{STYLE}
</style></head><body>
<h1>{esc(title)}</h1>
{content}
</body></html>
"""


def report_html(result: ReportedPlan, body: Body | Scene, mps: MPSet, title: str = "probepath plan",
                views: tuple[str, ...] = ("side", "top", "iso")) -> str:
    """The report as one self-contained HTML page (pictures embedded as PNG).

    Parameters
    ----------
    result : PlanResult
    body : Body or Scene
        A scene's fixture and table are drawn, and the MPs they hide listed.
    mps : MPSet
    title : str
    views : tuple of str
        Which of :data:`planner.report.pictures.VIEWS` to include.

    Returns
    -------
    str
    """
    return html_page(title, report_sections(result, body, mps, views))


def report_sections(result: ReportedPlan, body: Body | Scene, mps: MPSet,
                    views: tuple[str, ...] = ("side", "top", "iso"),
                    path_colour: str = "#333333") -> str:
    """The report's content below its title (what :func:`report_html` puts in its page;
    a cell's report has one per machine).

    Parameters
    ----------
    path_colour : str
        The path's colour in the pictures (a cell's machines have their own).

    Other parameters as :func:`report_html`.
    """
    esc = html.escape
    rows = "".join(
        f"<tr><td>{esc(label)}</td><td>{Summary.format_value(label, base, True)}</td>"
        f"<td>{Summary.format_value(label, opt, True)}</td>"
        f"<td>{rate:+.1f}%</td></tr>" for label, base, opt, rate in result.comparison())
    left = result.plan.summary.inaccessible
    left_rows = "".join(f"<tr><td>{esc(k)}</td><td>{esc(v)}</td></tr>" for k, v in left.items())
    shown: list[View] = [v for v in VIEWS if v in views]
    pngs = {v: render(body, mps, result.plan, v, (1200, 650), path_colour) for v in shown}
    pictures = "".join(
        f'<figure><img alt="{v} view" src="data:image/png;base64,'
        f'{base64.b64encode(png).decode()}"><figcaption>{v} view</figcaption></figure>'
        for v, png in pngs.items())
    stages = ", ".join(f"{esc(k)} {v:.1f} s" for k, v in result.stage_seconds.items())
    solver_rows = "".join(
        f"<tr><td>{esc(r['solver'])}</td><td>{r['cost']:,.1f}</td><td>{r['runtime']:.1f}</td>"
        f"<td>{r['iterations']}</td><td>{100 * r['gap']:.2f}%</td></tr>"
        for r in result.solver_comparison)
    solvers = (f"<h2>Solvers on this matrix (Table 3)</h2><table><tr><th>solver</th>"
               f"<th>cost (s)</th><th>runtime (s)</th><th>iterations</th><th>gap</th></tr>"
               f"{solver_rows}</table>" if solver_rows else
               "<p>No solver comparison was asked for (<code>--compare</code>, or the job's "
               "<code>solver.compare_seconds</code>).</p>")
    return f"""<p>{result.plan.summary.measured} MPs measured, {len(left)} left out.
Solver <b>{esc(result.solver)}</b>: tour {result.tour_cost:,.1f} s, lower bound
{result.lower_bound:,.1f} s, gap {100 * result.gap:.2f}%. Stages: {stages}.</p>
<p>Frame: machine coordinates, {esc(as_scene(body).body.frame)}.</p>
{_verification(result)}
{_fixture(result)}
{_features(result)}
<h2>Inspection time against hand programming (Table 4)</h2>
<p>The baseline is a competent hand program of the same MPs: each MP's closest free tip,
MPs grouped by tip, groups in order of the quickest turn, each swept nearest-neighbour,
clearance moves where a straight move is blocked.</p>
<table><tr><th>metric</th><th>baseline</th><th>optimised</th><th>change</th></tr>{rows}</table>
<p>Optimised {esc(result.plan.summary.touch_line())}.<br>
{esc(result.plan.summary.build_line() or "One probe build measures every MP.")}<br>
Baseline {esc(result.baseline.summary.touch_line())}.<br>
{esc(result.fixed_orientations() or "Head orientations: each MP's closest free one.")}</p>
{solvers}
<h2>Pictures</h2>{pictures}
<h2>MPs left out</h2>
<table><tr><th>MP</th><th>reason</th></tr>{left_rows or '<tr><td colspan="2">none</td></tr>'}
</table>"""


def _fixture(result: ReportedPlan) -> str:
    """The fixture parts and table the plan keeps clear of, and the MPs they hide."""
    scene = result.scene
    if not scene:
        return ""
    esc = html.escape
    parts = "".join(
        f"<tr><td>{esc(p['name'])}</td><td>{esc(p.get('source') or '-')}</td>"
        f"<td>{p['triangles']}</td><td><code>{esc(p.get('digest') or '-')[:16]}</code></td>"
        f"<td>{'yes' if p.get('closed') else 'no'}</td></tr>" for p in scene["fixture"])
    table = scene.get("table")
    where = ("none" if table is None else f"top at z = {table['z']:g} mm, " + (
        "a floor plate" if table.get("x") is None else
        f"x {table['x'][0]:g} to {table['x'][1]:g}, y {table['y'][0]:g} to {table['y'][1]:g}"))
    hidden = {k: v for k, v in result.plan.summary.inaccessible.items()
              if "fixture" in v or "table" in v}
    rows = "".join(f"<tr><td>{esc(k)}</td><td>{esc(v)}</td></tr>" for k, v in hidden.items())
    least = result.verification.get("fixture_distance", {}) if result.verification else {}
    kept = ", ".join(f"{esc(k)} {d:.1f}" for k, d in least.items())
    measured = f" Least distance the verifier measured (mm): {kept}." if kept else ""
    return (f"<h2>Fixture and table</h2><p>Every part of the probe keeps its own clearance "
            f"from them on every move (the body's exemptions at an MP do not apply). Table: "
            f"{esc(where)}.{measured}"
            f"</p><table><tr><th>fixture part</th><th>file</th><th>triangles</th>"
            f"<th>sha256</th><th>closed</th></tr>"
            f"{parts or '<tr><td colspan=5>none</td></tr>'}</table>"
            f"<p>{len(hidden)} MPs the fixture or table hides:</p>"
            f"<table><tr><th>MP</th><th>reason</th></tr>"
            f"{rows or '<tr><td colspan=2>none</td></tr>'}</table>")


def _features(result: ReportedPlan) -> str:
    """The holes and slots nearest their rims: the five with the least stem distance."""
    if not result.features:
        return ""
    esc = html.escape
    worst = sorted(result.features, key=lambda f: f["rim_distance"])[:5]
    rows = "".join(
        f"<tr><td>{esc(f['mp'])}</td><td>{esc(f['size'])}</td><td>{f['thickness']:g}</td>"
        f"<td>{f['tilt']:.1f}</td><td>{f['rim_distance']:.2f}</td>"
        f"<td>{f.get('verified_rim_distance', float('nan')):.2f}</td></tr>" for f in worst)
    return (f"<h2>Holes and slots</h2><p>{esc(worst_features(result.features))}.</p>"
            "<table><tr><th>MP</th><th>feature</th><th>sheet (mm)</th><th>tilt from the axis "
            "(deg)</th><th>stem from the rims (mm)</th><th>verifier (mm)</th></tr>"
            f"{rows}</table>")


def _verification(result: ReportedPlan) -> str:
    """The verifier's table: least distance of each part per move kind, and its contacts."""
    v = result.verification
    if not v:
        return "<p>The plan was not verified with the whole probe assembly.</p>"
    esc = html.escape
    kinds = sorted({k for per in v["min_distance"].values() for k in per})
    head = "".join(f"<th>{esc(k)}</th>" for k in kinds)
    body = "".join(
        f"<tr><td>{esc(part)}</td>" + "".join(
            f"<td>{per[k]:.2f}</td>" if k in per else "<td>-</td>" for k in kinds) + "</tr>"
        for part, per in v["min_distance"].items())
    contacts = "".join(
        f"<tr><td>{c['move']}</td><td>{esc(c['kind'])}</td><td>{esc(str(c['mp']))}</td>"
        f"<td>{esc(c['part'])}</td><td>{esc(c.get('obstacle') or c.get('against', ''))}</td>"
        f"<td>{c['distance']:.2f}</td><td>{c['clearance']:.2f}</td>"
        f"</tr>" for c in v["contacts"][:200])
    return (f"<h2>Verification with the whole probe</h2><p>{v['moves']} moves replayed "
            f"(tip, stem, probe body, head and ram, exact distances); "
            f"<b>{len(v['contacts'])}</b> with a part closer than its clearance. Not checked: "
            f"{esc('; '.join(v['exempt']))}.</p>"
            f"<table><tr><th>least distance (mm)</th>{head}</tr>{body}</table>"
            + (f"<table><tr><th>move</th><th>kind</th><th>MP</th><th>part</th>"
               f"<th>against</th><th>distance</th><th>clearance</th></tr>{contacts}</table>"
               if contacts else ""))

"""A cell's programs and report: one DMIS program per machine, all of them as a zip, and a
report with the makespan, the splits tried and each machine's Table 4."""

from __future__ import annotations

import html
import io
import zipfile

from planner.cell.plan import CellResult
from planner.geometry.body import Body
from planner.geometry.scene import Scene
from planner.io.dmis import DmisOptions, write_dmis
from planner.points import MPSet
from planner.report.html import html_page, report_sections


class IdleMachineError(LookupError):
    """A cell's machine has no program: no MP lies on its side of the plane."""


def machine_program(result: CellResult, name: str, mps: MPSet,
                    options: DmisOptions | None = None) -> str:
    """The DMIS program of the cell's machine ``name`` (its own home, head and MPs).

    Raises
    ------
    KeyError
        When the cell has no such machine, naming those it has.
    IdleMachineError
        When the machine measures nothing (no MP on its side).
    """
    m = result.machine(name)
    own = m.mps(mps)
    if m.result is None or own is None:
        raise IdleMachineError(f"machine {name!r} has no program: no MP is on its side of "
                               f"the plane")
    base = options or DmisOptions()
    named = DmisOptions(**{**vars(base), "program_name": f"{base.program_name}_{name}"})
    return write_dmis(m.result.plan, own, m.config, named, m.result.scene)


def zip_texts(files: dict[str, str]) -> bytes:
    """Text files by name, in one zip."""
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as z:
        for name, text in files.items():
            z.writestr(name, text)
    return buf.getvalue()


def programs_zip(result: CellResult, mps: MPSet, options: DmisOptions | None = None) -> bytes:
    """Every machine's program as ``<name>.dms`` in one zip (machines without MPs have
    none)."""
    return zip_texts({f"{m.name}.dms": machine_program(result, m.name, mps, options)
                      for m in result.machines if m.result is not None})


COLOURS = ("#1b4f72", "#b9770e")
"""Each machine's path colour, in the cell's order (pictures, report, 3D view)."""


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
    return html_page(title, f"""<p>Makespan (the longer program; the two run at the same time)
<b>{result.makespan:,.1f} s</b>; the two programs take {total:,.1f} s together. Split:
{esc(result.cell.split)}; the paper's split at the plane's first offset gives
{result.plane_split_makespan:,.1f} s.</p>
<p>{esc(result.separation())}.</p>
<table><tr><th>plane offset (mm)</th>{names}<th>makespan (s)</th><th></th></tr>{trials}
</table>
{"".join(sections)}""")

"""A plan's output files, written the same way for one machine and for a cell."""

from __future__ import annotations

import io
import zipfile
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from planner.config import PlanConfig
    from planner.geometry.body import Body
    from planner.geometry.scene import Scene
    from planner.io.dmis import DmisOptions
    from planner.pipeline.kinds import Result
    from planner.points import MPSet


def output_files(result: Result, body: Body | Scene, mps: MPSet, config: PlanConfig,
                 options: DmisOptions | None = None) -> dict[str, str]:
    """Every output by its file name: ``plan.json``, each DMIS program (``program.dms``, or
    ``<machine>.dms`` for a cell's machines), ``report.html`` and ``summary.txt``."""
    import json
    files = {"plan.json": json.dumps(result.to_dict(), indent=1)}  # as Result.save writes
    files.update(result.programs(mps, config, options))
    files["report.html"] = result.report(body, mps)
    files["summary.txt"] = result.summary() + "\n"
    return files


def write_outputs(result: Result, body: Body | Scene, mps: MPSet, config: PlanConfig,
                  outdir: str | Path, options: DmisOptions | None = None) -> list[str]:
    """Write :func:`output_files` into ``outdir`` (made when missing); their names."""
    out = Path(outdir)
    out.mkdir(parents=True, exist_ok=True)
    files = output_files(result, body, mps, config, options)
    for name, text in files.items():
        (out / name).write_text(text, encoding="utf-8")
    return list(files)


def zip_texts(files: dict[str, str]) -> bytes:
    """Text files by name, in one zip."""
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as z:
        for name, text in files.items():
            z.writestr(name, text)
    return buf.getvalue()

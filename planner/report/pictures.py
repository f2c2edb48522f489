"""Pictures of the body, the MPs and the probe path from standard views (no display needed)."""

from __future__ import annotations

import io
from collections.abc import Sequence
from typing import Any, Literal

import numpy as np

from planner.arrays import FloatArray
from planner.geometry.body import Body
from planner.geometry.scene import Scene, as_scene
from planner.paths.assembly import TRAVEL, MoveKind, Plan
from planner.points import MPSet, MPType
from planner.report.scene import FIXTURE_COLOUR, TABLE_COLOUR, drawn_meshes

View = Literal["side", "top", "front", "iso"]
VIEWS: tuple[View, ...] = ("side", "top", "front", "iso")
"""side: from -Y (x right, z up); top: from +Z; front: from -X; iso: from (-1, -1, 1)."""

TYPE_COLOURS = {MPType.SURFACE: "#1f77b4", MPType.TRIM: "#2ca02c", MPType.HOLE: "#d62728",
                MPType.THREAD: "#9467bd", MPType.CIRCULAR_SLOT: "#ff7f0e",
                MPType.SQUARE_SLOT: "#17becf"}
MAX_FACES = 40000
BODY_COLOUR = "#c8ccd4"


def _axes(view: View) -> FloatArray:
    """Rows: the screen's right and up directions and the viewing direction (into the page)."""
    if view == "side":
        return np.array([[1.0, 0, 0], [0, 0, 1], [0, 1, 0]])
    if view == "top":
        return np.array([[1.0, 0, 0], [0, 1, 0], [0, 0, -1]])
    if view == "front":
        return np.array([[0.0, -1, 0], [0, 0, 1], [1, 0, 0]])
    look = np.array([1.0, 1, -1]) / np.sqrt(3)
    right = np.cross(look, [0, 0, 1.0])
    right /= np.linalg.norm(right)
    return np.array([right, np.cross(right, look), look])


def _draw_path(ax: Any, axes: FloatArray, drawn_plan: Plan, name: str, colour: str,
               first: bool) -> None:
    """One plan's path on ``ax``: its travel in ``colour``, its dummy points and head
    rotations (named in the legend for the ``first`` plan only)."""
    pts = np.array([m.end for m in drawn_plan.moves if m.kind in TRAVEL])
    if len(pts):
        path = pts @ axes.T
        ax.plot(path[:, 0], path[:, 1], lw=0.6, c=colour, zorder=2, label=name)
    dummies = np.array([m.end for m in drawn_plan.moves if m.kind == MoveKind.DUMMY]).reshape(-1, 3)
    if len(dummies):
        d = dummies @ axes.T
        ax.scatter(d[:, 0], d[:, 1], marker="x", s=14, c="black", zorder=4,
                   label="dummy points" if first else None)
    turns = np.array([m.end for m in drawn_plan.moves if m.kind == MoveKind.ROTATE]).reshape(-1, 3)
    if len(turns):
        r = turns @ axes.T
        ax.scatter(r[:, 0], r[:, 1], marker="^", s=22, c="#e377c2", zorder=4,
                   label="head rotations" if first else None)


def _triangles(body: Body, extra: Sequence[tuple[str, Body, str]], axes: FloatArray) -> Any:
    """The body's triangles (decimated to :data:`MAX_FACES`) and the ``extra`` meshes' in
    their colours, projected on ``axes`` and ordered far to near: a PolyCollection."""
    from matplotlib.collections import PolyCollection
    from matplotlib.colors import to_rgba_array

    faces = body.faces
    if len(faces) > MAX_FACES:
        faces = faces[np.linspace(0, len(faces) - 1, MAX_FACES).astype(int)]
    meshes = [(body.vertices[faces], BODY_COLOUR), *((m.vertices[m.faces], c)
                                                      for _, m, c in extra)]
    tri = np.concatenate([t for t, _ in meshes]) @ axes.T  # (m, 3, 3) screen x, y, depth
    # RGBA rows (m, 4) rather than m colour names, which matplotlib would parse one by one
    palette = to_rgba_array([c for _, c in meshes], alpha=0.6)
    colours = palette[np.repeat(np.arange(len(meshes)), [len(t) for t, _ in meshes])]
    order = np.argsort(-tri[:, :, 2].mean(axis=1), kind="stable")  # far to near
    # an (m, 3, 2) array, not a list: matplotlib's fast path makes its paths from one template
    flat: Any = tri[order][:, :, :2]
    return PolyCollection(flat, facecolors=colours[order], edgecolors="none")


def render(body: Body | Scene, mps: MPSet, plan: Plan | None, view: View = "side",
           size: tuple[int, int] = (1600, 900), path_colour: str = "#333333",
           paths: Sequence[tuple[str, Plan, str]] = ()) -> bytes:
    """A PNG of the body (decimated when large), MPs coloured by type, the path with its
    dummy points and head rotations, and inaccessible MPs circled in red.

    Parameters
    ----------
    body : Body or Scene
        A scene's fixture parts and table top are drawn in their own colours.
    mps : MPSet
    plan : Plan, optional
    view : {"side", "top", "front", "iso"}
    size : (width, height) in pixels
    path_colour : str
        A matplotlib colour for the path.
    paths : sequence of (name, Plan, colour)
        More plans drawn the same way, each in its colour and named in the legend (a
        cell's machines; ``plan`` is then usually None).

    Returns
    -------
    bytes
        PNG data.
    """
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as exc:  # pragma: no cover
        raise ImportError("pictures need matplotlib: pip install matplotlib") from exc
    axes = _axes(view)
    extra = drawn_meshes(body)
    dpi = 100
    fig = plt.figure(figsize=(size[0] / dpi, size[1] / dpi), dpi=dpi)
    ax = fig.add_axes((0.01, 0.01, 0.98, 0.94))
    ax.add_collection(_triangles(as_scene(body).body, extra, axes))
    for label, colour in (("fixture", FIXTURE_COLOUR), ("table", TABLE_COLOUR)):
        if any(c == colour for _, _, c in extra):  # a legend entry for what is drawn
            ax.fill([], [], color=colour, alpha=0.6, label=label)
    drawn = [("path", plan, path_colour)] if plan is not None else []
    drawn += list(paths)
    left_out = {k for _, p, _ in drawn for k in p.summary.inaccessible}
    pos = mps.positions @ axes.T
    for t, colour in TYPE_COLOURS.items():
        k = np.array([p.type == t for p in mps])
        if k.any():
            ax.scatter(pos[k, 0], pos[k, 1], s=9, c=colour, label=t.value, zorder=3)
    bad = np.array([p.id in left_out for p in mps])
    if bad.any():
        ax.scatter(pos[bad, 0], pos[bad, 1], s=80, facecolors="none", edgecolors="red",
                   linewidths=1.5, label="inaccessible", zorder=4)
    for n_drawn, (name, drawn_plan, colour) in enumerate(drawn):
        _draw_path(ax, axes, drawn_plan, name, colour, first=n_drawn == 0)
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.axis("off")
    ax.legend(loc="upper right", fontsize=8, ncols=2, framealpha=0.8)
    title = f"{view} view" + "".join(
        f", {name + ' ' if paths else ''}{p.summary.measured} MPs, "
        f"{p.summary.total_time:.0f} s" for name, p, _ in drawn)
    fig.suptitle(title, fontsize=11)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)
    plt.close(fig)
    return buf.getvalue()

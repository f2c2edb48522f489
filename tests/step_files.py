"""Small STEP (ISO 10303-21, AP214) files generated in code for tests.

The files are written from first principles by :class:`_StepBuilder`, which numbers the
entities as it adds them. Lengths are in millimetres. Each file holds one closed solid
(``MANIFOLD_SOLID_BREP`` over a ``CLOSED_SHELL``) with the product and representation
entities a reader such as OpenCASCADE expects.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

Vec = tuple[float, float, float]

_SCHEMA = "AUTOMOTIVE_DESIGN { 1 0 10303 214 1 1 1 1 }"


def _real(value: float) -> str:
    """Format a float as a STEP real (always with a decimal point)."""
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"STEP reals must be finite, got {value!r}")
    if value == 0.0:
        return "0."
    text = repr(value)
    mantissa, _, exponent = text.partition("e")
    if "." not in mantissa:
        mantissa += "."
    elif mantissa.endswith(".0"):
        mantissa = mantissa[:-1]
    return f"{mantissa}E{exponent}" if exponent else mantissa


def _string(text: str) -> str:
    """Quote a STEP string, doubling apostrophes."""
    return "'" + text.replace("'", "''") + "'"


def _sub(a: Vec, b: Vec) -> Vec:
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def _dot(a: Vec, b: Vec) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _unit(a: Vec) -> tuple[Vec, float]:
    length = math.sqrt(_dot(a, a))
    return (a[0] / length, a[1] / length, a[2] / length), length


class _StepBuilder:
    """Collect STEP entities and B-rep topology, numbering entities ``#1, #2, ...``."""

    def __init__(self) -> None:
        self._entities: list[str] = []
        self._vertices: dict[str, tuple[int, Vec]] = {}
        # edge name -> (EDGE_CURVE id, start vertex name, end vertex name)
        self._edges: dict[str, tuple[int, str, str]] = {}
        # edge name -> [uses forward, uses reversed], to check the shell is closed
        self._uses: dict[str, list[int]] = {}
        self._faces: list[int] = []

    # -- entities ------------------------------------------------------------------------------

    def add(self, entity: str) -> str:
        """Append one entity (without its ``#n =``) and return its reference ``#n``."""
        self._entities.append(entity)
        return f"#{len(self._entities)}"

    def point(self, p: Vec) -> str:
        return self.add(f"CARTESIAN_POINT('',({','.join(_real(c) for c in p)}))")

    def direction(self, d: Vec) -> str:
        return self.add(f"DIRECTION('',({','.join(_real(c) for c in d)}))")

    def placement(self, origin: Vec, axis: Vec, ref: Vec) -> str:
        o, z, x = self.point(origin), self.direction(axis), self.direction(ref)
        return self.add(f"AXIS2_PLACEMENT_3D('',{o},{z},{x})")

    # -- topology ------------------------------------------------------------------------------

    def vertex(self, name: str, p: Vec) -> None:
        ref = self.add(f"VERTEX_POINT('',{self.point(p)})")
        self._vertices[name] = (int(ref[1:]), p)

    def coords(self, name: str) -> Vec:
        return self._vertices[name][1]

    def _edge(self, name: str, start: str, end: str, curve: str) -> None:
        v0, v1 = self._vertices[start][0], self._vertices[end][0]
        ref = self.add(f"EDGE_CURVE('',#{v0},#{v1},{curve},.T.)")
        self._edges[name] = (int(ref[1:]), start, end)
        self._uses[name] = [0, 0]

    def line(self, start: str, end: str) -> None:
        """A straight edge from vertex ``start`` to vertex ``end``, named ``start-end``."""
        p0, p1 = self._vertices[start][1], self._vertices[end][1]
        d, length = _unit(_sub(p1, p0))
        vector = self.add(f"VECTOR('',{self.direction(d)},{_real(length)})")
        curve = self.add(f"LINE('',{self.point(p0)},{vector})")
        self._edge(f"{start}-{end}", start, end, curve)

    def arc(self, name: str, start: str, end: str, circle: str) -> None:
        """An edge along ``circle`` counter-clockwise (about its axis) from ``start`` to ``end``."""
        self._edge(name, start, end, circle)

    def circle(self, centre: Vec, axis: Vec, ref: Vec, radius: float) -> str:
        return self.add(f"CIRCLE('',{self.placement(centre, axis, ref)},{_real(radius)})")

    def _oriented(self, name: str, forward: bool) -> str:
        self._uses[name][0 if forward else 1] += 1
        flag = ".T." if forward else ".F."
        return self.add(f"ORIENTED_EDGE('',*,*,#{self._edges[name][0]},{flag})")

    def _between(self, a: str, b: str) -> tuple[str, bool]:
        """The line edge joining vertices ``a`` and ``b``, and whether it runs ``a`` to ``b``."""
        if f"{a}-{b}" in self._edges:
            return f"{a}-{b}", True
        return f"{b}-{a}", False

    def loop(self, edges: Sequence[tuple[str, bool]]) -> str:
        """An ``EDGE_LOOP`` of (edge name, forward) pairs, checked to be connected."""
        ends = []
        for name, forward in edges:
            _, start, end = self._edges[name]
            ends.append((start, end) if forward else (end, start))
        for (_, end), (start, _) in zip(ends, ends[1:] + ends[:1], strict=True):
            if end != start:
                raise ValueError(f"edge loop is not connected at {end!r} / {start!r}")
        refs = [self._oriented(name, forward) for name, forward in edges]
        return self.add(f"EDGE_LOOP('',({','.join(refs)}))")

    def polygon(self, corners: Sequence[str], normal: Vec) -> str:
        """An ``EDGE_LOOP`` through ``corners``, turned counter-clockwise about ``normal``."""
        pts = [self._vertices[c][1] for c in corners]
        newell = [0.0, 0.0, 0.0]
        for p, q in zip(pts, pts[1:] + pts[:1], strict=True):
            newell[0] += (p[1] - q[1]) * (p[2] + q[2])
            newell[1] += (p[2] - q[2]) * (p[0] + q[0])
            newell[2] += (p[0] - q[0]) * (p[1] + q[1])
        if _dot((newell[0], newell[1], newell[2]), normal) < 0:
            corners = list(reversed(corners))
        pairs = zip(corners, [*corners[1:], corners[0]], strict=True)
        return self.loop([self._between(a, b) for a, b in pairs])

    def face(
        self, surface: str, outer: str, inner: Sequence[str] = (), same_sense: bool = True
    ) -> None:
        """An ``ADVANCED_FACE``; loops run counter-clockwise about its outward normal."""
        bounds = [self.add(f"FACE_OUTER_BOUND('',{outer},.T.)")]
        bounds += [self.add(f"FACE_BOUND('',{loop},.T.)") for loop in inner]
        flag = ".T." if same_sense else ".F."
        self._faces.append(
            int(self.add(f"ADVANCED_FACE('',({','.join(bounds)}),{surface},{flag})")[1:])
        )

    def plane(self, origin: Vec, normal: Vec, ref: Vec) -> str:
        return self.add(f"PLANE('',{self.placement(origin, normal, ref)})")

    def cylinder(self, origin: Vec, axis: Vec, ref: Vec, radius: float) -> str:
        placement = self.placement(origin, axis, ref)
        return self.add(f"CYLINDRICAL_SURFACE('',{placement},{_real(radius)})")

    # -- file ----------------------------------------------------------------------------------

    def finish(self, name: str) -> str:
        """Wrap the faces into a solid, add product/context entities and return the file text."""
        open_edges = [e for e, uses in self._uses.items() if uses != [1, 1]]
        if open_edges:
            raise ValueError(f"shell is not closed; edges used wrongly: {open_edges}")
        faces = ",".join(f"#{f}" for f in self._faces)
        shell = self.add(f"CLOSED_SHELL('',({faces}))")
        solid = self.add(f"MANIFOLD_SOLID_BREP({_string(name)},{shell})")

        length = self.add("( LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT(.MILLI.,.METRE.) )")
        angle = self.add("( NAMED_UNIT(*) PLANE_ANGLE_UNIT() SI_UNIT($,.RADIAN.) )")
        solid_angle = self.add("( NAMED_UNIT(*) SI_UNIT($,.STERADIAN.) SOLID_ANGLE_UNIT() )")
        uncertainty = self.add(
            f"UNCERTAINTY_MEASURE_WITH_UNIT(LENGTH_MEASURE(1.E-07),{length},"
            "'distance_accuracy_value','confusion accuracy')"
        )
        context = self.add(
            "( GEOMETRIC_REPRESENTATION_CONTEXT(3) "
            f"GLOBAL_UNCERTAINTY_ASSIGNED_CONTEXT(({uncertainty})) "
            f"GLOBAL_UNIT_ASSIGNED_CONTEXT(({length},{angle},{solid_angle})) "
            "REPRESENTATION_CONTEXT('Context #1','3D Context with UNIT and UNCERTAINTY') )"
        )
        origin = self.placement((0.0, 0.0, 0.0), (0.0, 0.0, 1.0), (1.0, 0.0, 0.0))
        shape = self.add(f"SHAPE_REPRESENTATION('',({origin}),{context})")
        brep = self.add(f"ADVANCED_BREP_SHAPE_REPRESENTATION('',({origin},{solid}),{context})")
        self.add(f"SHAPE_REPRESENTATION_RELATIONSHIP('','',{shape},{brep})")

        app = self.add(
            "APPLICATION_CONTEXT('core data for automotive mechanical design processes')"
        )
        self.add(
            "APPLICATION_PROTOCOL_DEFINITION('international standard','automotive_design',"
            f"2000,{app})"
        )
        product_context = self.add(f"PRODUCT_CONTEXT('',{app},'mechanical')")
        quoted = _string(name)
        product = self.add(f"PRODUCT({quoted},{quoted},'',({product_context}))")
        self.add(f"PRODUCT_RELATED_PRODUCT_CATEGORY('part',$,({product}))")
        formation = self.add(f"PRODUCT_DEFINITION_FORMATION('','',{product})")
        definition_context = self.add(
            f"PRODUCT_DEFINITION_CONTEXT('part definition',{app},'design')"
        )
        definition = self.add(f"PRODUCT_DEFINITION('design','',{formation},{definition_context})")
        definition_shape = self.add(f"PRODUCT_DEFINITION_SHAPE('','',{definition})")
        self.add(f"SHAPE_DEFINITION_REPRESENTATION({definition_shape},{shape})")

        header = [
            "ISO-10303-21;",
            "HEADER;",
            f"FILE_DESCRIPTION(({_string(name)}),'2;1');",
            f"FILE_NAME({_string(name + '.step')},'2000-01-01T00:00:00',(''),(''),'','','');",
            f"FILE_SCHEMA(('{_SCHEMA}'));",
            "ENDSEC;",
            "DATA;",
        ]
        data = [f"#{i} = {entity};" for i, entity in enumerate(self._entities, start=1)]
        return "\n".join([*header, *data, "ENDSEC;", "END-ISO-10303-21;", ""])


def _check_positive(**values: float) -> None:
    for key, value in values.items():
        if not (math.isfinite(value) and value > 0):
            raise ValueError(f"{key} must be a positive finite number, got {value!r}")


def _box(b: _StepBuilder, width: float, depth: float, height: float, hole: bool) -> None:
    """Add the box's vertices, edges and side faces; also top and bottom unless ``hole``."""
    for i, x in enumerate((0.0, width)):
        for j, y in enumerate((0.0, depth)):
            for k, z in enumerate((0.0, height)):
                b.vertex(f"c{i}{j}{k}", (float(x), float(y), float(z)))
    for k in (0, 1):  # rectangles at the bottom and the top
        b.line(f"c00{k}", f"c10{k}")
        b.line(f"c10{k}", f"c11{k}")
        b.line(f"c11{k}", f"c01{k}")
        b.line(f"c01{k}", f"c00{k}")
    for i in (0, 1):  # vertical edges
        for j in (0, 1):
            b.line(f"c{i}{j}0", f"c{i}{j}1")
    sides: list[tuple[list[str], Vec]] = [
        (["c000", "c100", "c101", "c001"], (0.0, -1.0, 0.0)),
        (["c010", "c110", "c111", "c011"], (0.0, 1.0, 0.0)),
        (["c000", "c010", "c011", "c001"], (-1.0, 0.0, 0.0)),
        (["c100", "c110", "c111", "c101"], (1.0, 0.0, 0.0)),
    ]
    if not hole:
        sides.append((["c000", "c100", "c110", "c010"], (0.0, 0.0, -1.0)))
        sides.append((["c001", "c101", "c111", "c011"], (0.0, 0.0, 1.0)))
    for corners, normal in sides:
        first = b.coords(corners[0])
        ref, _ = _unit(_sub(b.coords(corners[1]), first))
        b.face(b.plane(first, normal, ref), b.polygon(corners, normal))


def box_step(width: float, depth: float, height: float) -> str:
    """Return a STEP file of an axis-aligned box.

    Parameters
    ----------
    width, depth, height : float
        Extents along x, y and z in millimetres; the box spans ``[0, width] x [0, depth] x
        [0, height]``.

    Returns
    -------
    str
        The text of an AP214 STEP file holding one closed solid.
    """
    _check_positive(width=width, depth=depth, height=height)
    b = _StepBuilder()
    _box(b, width, depth, height, hole=False)
    return b.finish("box")


def plate_with_hole_step(width: float, depth: float, height: float, radius: float) -> str:
    """Return a STEP file of a box with a cylindrical through-hole along z.

    The box spans ``[0, width] x [0, depth] x [0, height]``; the hole is centred at
    ``(width / 2, depth / 2)``. The hole wall is two half-cylinder faces split by vertical
    line edges at ``x = width / 2 +- radius``, so no seam edge is needed.

    Parameters
    ----------
    width, depth, height : float
        Extents of the box along x, y and z in millimetres.
    radius : float
        Radius of the hole in millimetres; the hole must lie strictly inside the plate
        (``2 * radius < min(width, depth)``).

    Returns
    -------
    str
        The text of an AP214 STEP file holding one closed solid.
    """
    _check_positive(width=width, depth=depth, height=height, radius=radius)
    if not 2 * radius < min(width, depth):
        raise ValueError(f"hole of radius {radius} does not fit in a {width} x {depth} plate")
    cx, cy = width / 2, depth / 2
    b = _StepBuilder()
    _box(b, width, depth, height, hole=True)

    up, x_dir = (0.0, 0.0, 1.0), (1.0, 0.0, 0.0)
    # "a" at angle 0 and "b" at angle pi on the hole's circle, at the bottom (0) and top (1)
    for k, z in enumerate((0.0, float(height))):
        b.vertex(f"a{k}", (cx + radius, cy, z))
        b.vertex(f"b{k}", (cx - radius, cy, z))
        circle = b.circle((cx, cy, z), up, x_dir, radius)
        b.arc(f"pos{k}", f"a{k}", f"b{k}", circle)  # through +y
        b.arc(f"neg{k}", f"b{k}", f"a{k}", circle)  # through -y
    b.line("a0", "a1")
    b.line("b0", "b1")

    # bottom: outward normal -z, so the hole loop runs counter-clockwise seen from +z
    bottom = b.polygon(["c000", "c100", "c110", "c010"], (0.0, 0.0, -1.0))
    hole = b.loop([("pos0", True), ("neg0", True)])
    b.face(b.plane((cx, cy, 0.0), (0.0, 0.0, -1.0), x_dir), bottom, [hole])
    # top: outward normal +z, so the hole loop runs clockwise seen from +z
    top = b.polygon(["c001", "c101", "c111", "c011"], up)
    hole = b.loop([("neg1", False), ("pos1", False)])
    b.face(b.plane((cx, cy, float(height)), up, x_dir), top, [hole])
    # the hole wall faces the axis, against the cylinder's normal
    wall = b.cylinder((cx, cy, 0.0), up, x_dir, radius)
    half = b.loop([("a0-a1", True), ("pos1", True), ("b0-b1", False), ("pos0", False)])
    b.face(wall, half, same_sense=False)
    half = b.loop([("b0-b1", True), ("neg1", True), ("a0-a1", False), ("neg0", False)])
    b.face(wall, half, same_sense=False)
    return b.finish("plate_with_hole")

"""A reader for the DMIS subset probepath writes: a lark grammar, and the semantic checks of
shared/reference/DMIS.md."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from lark import Lark, Token, Tree

GRAMMAR = r"""
?statement: assign | command
assign: label "=" command
label: NAME "(" NAME ")"
command: NAME ("/" [arg ("," arg)*])?
?arg: NUMBER -> number
    | STRING -> string
    | label
    | NAME -> word
NAME: /[A-Z][A-Z0-9_]*/
NUMBER: /[-+]?\d+(\.\d+)?/
STRING: /'[^']*'/
%ignore " "
"""
PARSER = Lark(GRAMMAR, start="statement", parser="lalr")


@dataclass
class Statement:
    """One statement: an optional assigned label, the major word, the minor word and args."""

    target: tuple[str, str] | None
    major: str
    args: list[object]


@dataclass
class Program:
    """What the reader recovered."""

    statements: list[Statement]
    events: list[tuple[str, object]] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    tip: list[tuple[float, float, float]] = field(default_factory=list)
    """The tip centre's targets as a CMM runs the program: every GOTO, and for each PTMEAS
    its pre-hit point (``point + (ball radius + APPRCH) * vector``, when the tip is not there
    already), the nominal point, and the retract point (``RETRCT`` from the ball)."""


def _arg(node: Tree | Token) -> object:
    if isinstance(node, Tree):
        if node.data == "number":
            return float(node.children[0])
        if node.data == "string":
            return str(node.children[0])[1:-1]
        if node.data == "word":
            return str(node.children[0])
        if node.data == "label":
            return (str(node.children[0]), str(node.children[1]))
    raise ValueError(f"unexpected {node}")


def _command(tree: Tree) -> tuple[str, list[object]]:
    name = str(tree.children[0])
    args = [_arg(c) for c in tree.children[1:] if c is not None]
    return name, args


def statements(text: str) -> list[Statement]:
    """Join '$' continuations, drop '$$' comments, parse every statement."""
    out, pending = [], ""
    for raw in text.splitlines():
        assert len(raw) <= 80, f"line longer than 80 characters: {raw}"
        line = raw.split("$$", 1)[0].rstrip()
        if not line:
            continue
        if line.endswith("$"):
            pending += line[:-1]
            continue
        line, pending = pending + line, ""
        assert len(line) <= 256, "statement longer than 256 characters"
        tree = PARSER.parse(line)
        if tree.data == "assign":
            label = tree.children[0]
            name, args = _command(tree.children[1])
            target = (str(label.children[0]), str(label.children[1]))
            out.append(Statement(target, name, args))
        else:
            name, args = _command(tree)
            out.append(Statement(None, name, args))
    return out


def read(text: str) -> Program:
    """Parse and check the program; events are the moves, touches and sensor selections."""
    sts = statements(text)
    prog = Program(sts)
    assert sts[0].major == "DMISMN", "DMISMN must come first"
    assert sts[-1].major == "ENDFIL" and sum(s.major == "ENDFIL" for s in sts) == 1
    features: dict[str, str] = {}
    sensors: set[str] = set()
    tolerances: set[str] = set()
    open_block: tuple[str, int, int] | None = None
    balls: dict[str, float] = {}
    ball = apprch = retrct = float("nan")

    def go(point: np.ndarray) -> None:
        p = (float(point[0]), float(point[1]), float(point[2]))
        if not prog.tip or np.linalg.norm(np.subtract(prog.tip[-1], p)) > 1e-6:
            prog.tip.append(p)

    for s in sts:
        minor = s.args[0] if s.args and isinstance(s.args[0], str) else None
        if s.target is not None:
            kind, name = s.target
            if kind == "F":
                assert s.major == "FEAT"
                features[name] = str(minor)
                _unit([a for a in s.args if isinstance(a, float)], str(minor))
            elif kind == "S":
                assert s.major == "SNSDEF"
                sensors.add(name)
                balls[name] = float(s.args[-1])  # type: ignore[arg-type]
            elif kind == "T":
                assert s.major == "TOL"
                tolerances.add(name)
            continue
        if s.major == "SNSLCT":
            label = s.args[0]
            assert isinstance(label, tuple) and label[1] in sensors, f"undefined sensor {label}"
            prog.events.append(("S", label[1]))
            ball = balls[label[1]]
        elif s.major == "SNSET":
            value = float(s.args[1])  # type: ignore[arg-type]
            if s.args[0] == "APPRCH":
                apprch = value
            elif s.args[0] == "RETRCT":
                retrct = value
        elif s.major == "GOTO":
            assert s.args[0] == "CART"
            prog.events.append(("GOTO", tuple(float(a) for a in s.args[1:4])))  # type: ignore[arg-type]
            go(np.array(s.args[1:4], dtype=float))
        elif s.major == "MEAS":
            assert open_block is None, "MEAS inside a MEAS block"
            label = s.args[1]
            assert isinstance(label, tuple) and label[1] in features, "feature not defined"
            assert features[label[1]] == minor, "MEAS type differs from the feature's"
            open_block = (label[1], int(float(s.args[2])), 0)  # type: ignore[arg-type]
        elif s.major == "PTMEAS":
            assert open_block is not None, "PTMEAS outside a block"
            vals = [float(a) for a in s.args[1:7]]  # type: ignore[arg-type]
            assert abs(np.linalg.norm(vals[3:]) - 1) < 1e-3, "PTMEAS vector is not unit"
            open_block = (open_block[0], open_block[1], open_block[2] + 1)
            prog.events.append(("PT", tuple(vals[:3])))
            point, vector = np.array(vals[:3]), np.array(vals[3:])
            go(point + (ball / 2 + apprch) * vector)
            go(point)
            go(point + (ball / 2 + retrct) * vector)
        elif s.major == "ENDMES":
            assert open_block is not None, "ENDMES without MEAS"
            if open_block[1] != open_block[2]:
                prog.warnings.append(f"{open_block[0]}: {open_block[2]} touches, "
                                     f"MEAS says {open_block[1]}")
            open_block = None
        elif s.major == "OUTPUT":
            for a in s.args:
                if isinstance(a, tuple) and a[0] == "TA":
                    assert a[1] in tolerances, f"undefined tolerance {a[1]}"
                if isinstance(a, tuple) and a[0] == "FA":
                    assert a[1] in features
    assert open_block is None, "a MEAS block is not closed"
    return prog


def _unit(numbers: list[float], kind: str) -> None:
    """The direction vectors of a feature definition have unit length."""
    vectors = {"POINT": [numbers[3:6]], "CIRCLE": [numbers[3:6]],
               "CPARLN": [numbers[3:6], numbers[6:9]]}.get(kind, [])
    for v in vectors:
        assert abs(np.linalg.norm(v) - 1) < 1e-3, f"{kind} vector {v} is not unit"

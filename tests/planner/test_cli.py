"""The probepath command line."""

from __future__ import annotations

import json

import pytest
import trimesh

from planner.cli import main
from planner.io.mps import write_mps_csv
from planner.points import MPSet
from tests.scenes import mp, plate_with_wall


def _files(tmp_path):
    body = plate_with_wall(30.0)
    mesh = tmp_path / "plate.stl"
    trimesh.Trimesh(body.vertices, body.faces).export(mesh)
    csv = tmp_path / "mps.csv"
    write_mps_csv(MPSet([mp("A", (50, 0, 0), (0, 0, 1)), mp("B", (150, 0, 0), (0, 0, 1)),
                         mp("W", (95, 0, 15), (-1, 0, 0))]), csv)
    cfg = tmp_path / "cfg.toml"
    cfg.write_text("home = [100.0, 0.0, 300.0]\n")
    return mesh, csv, cfg


def test_plan_writes_plan_json_and_a_summary(tmp_path, capsys) -> None:
    """`probepath plan` writes plan.json (the plan and the baseline) and summary.txt."""
    mesh, csv, cfg = _files(tmp_path)
    out = tmp_path / "out"
    code = main(["plan", str(mesh), str(csv), "--config", str(cfg), "--workers", "1",
                 "--time-limit", "1", "-o", str(out)])
    assert code == 0
    data = json.loads((out / "plan.json").read_text())
    assert sorted(data["plan"]["sequence"]) == ["A", "B", "W"]
    assert "total inspection time" in (out / "summary.txt").read_text()
    assert (out / "program.dms").read_text().startswith("DMISMN/")
    assert "data:image/png;base64," in (out / "report.html").read_text()
    assert "gap" in capsys.readouterr().out


def test_bad_input_gives_exit_code_2_and_names_the_field(tmp_path, capsys) -> None:
    """A configuration with a negative speed is refused with its field name."""
    mesh, csv, _ = _files(tmp_path)
    bad = tmp_path / "bad.json"
    bad.write_text('{"speed": -1}')
    assert main(["plan", str(mesh), str(csv), "--config", str(bad), "-o", str(tmp_path)]) == 2
    assert "config.speed" in capsys.readouterr().err


def test_machine_option_plans_for_that_kind_and_names_it_in_the_outputs(tmp_path) -> None:
    """`--machine bridge` plans for a bridge without a config file's say: the plan, the DMIS
    header and the report name it; the default is the config's, a horizontal arm."""
    mesh, csv, cfg = _files(tmp_path)
    for kind in ("bridge", None):
        out = tmp_path / f"out-{kind}"
        args = ["plan", str(mesh), str(csv), "--config", str(cfg), "--workers", "1",
                "--time-limit", "0.5", "--bound-time", "0.5", "-o", str(out)]
        assert main(args + (["--machine", kind] if kind else [])) == 0
        data = json.loads((out / "plan.json").read_text())
        expected = kind or "horizontal_arm"
        assert data["machine"]["kind"] == expected
        header = [line for line in (out / "program.dms").read_text().splitlines()
                  if line.startswith("$$ machine ")]
        assert header and header[0].startswith(f"$$ machine {expected},")


def test_an_unknown_machine_or_one_beside_a_cell_is_refused_naming_the_option(
        tmp_path, capsys) -> None:
    """An unknown kind exits 2 listing the kinds; --machine with --cell exits 2 naming
    `machine` (the cell places its own machines), and nothing is written."""
    mesh, csv, cfg = _files(tmp_path)
    out = tmp_path / "out"
    with pytest.raises(SystemExit) as exc:
        main(["plan", str(mesh), str(csv), "--machine", "gantry", "-o", str(out)])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert "--machine" in err and "bridge" in err and "horizontal_arm" in err
    assert main(["plan", str(mesh), str(csv), "--config", str(cfg), "--machine", "bridge",
                 "--cell", "two-arms", "-o", str(out)]) == 2
    assert "machine" in capsys.readouterr().err
    assert not out.exists()


@pytest.mark.slow
def test_compare_prints_every_solver(tmp_path, capsys) -> None:
    """`probepath compare` prints a row per solver with cost, runtime and gap."""
    mesh, csv, cfg = _files(tmp_path)
    assert main(["compare", str(mesh), str(csv), "--config", str(cfg), "--workers", "1",
                 "--time-limit", "0.2"]) == 0
    out = capsys.readouterr().out
    for name in ("sa", "aco", "ga", "default"):
        assert f"\n{name}" in out
    # every gap is measured against the one bound printed below the table
    bound = float(out.split("lower bound ")[1].split()[0])
    for line in out.splitlines():
        if line.split()[:1] and line.split()[0] in ("sa", "aco", "ga", "default"):
            cost, gap = float(line.split()[1]), float(line.split()[-1].rstrip("%"))
            assert gap == pytest.approx(100 * (cost - bound) / bound, abs=0.01 + 1e-3 * gap)


def test_example_writes_the_body_and_mps(tmp_path) -> None:
    """`probepath example` writes the STL and the CSV."""
    assert main(["example", "-o", str(tmp_path)]) == 0
    assert (tmp_path / "example_body.stl").stat().st_size > 1_000_000
    assert len((tmp_path / "example_mps.csv").read_text().splitlines()) == 544


def test_a_misspelt_solver_parameter_in_the_file_is_refused_by_name(tmp_path, capsys) -> None:
    """`--solver sa --solver-params` with ``coolling`` exits 2 naming the key and the valid ones,
    before any planning."""
    mesh, csv, _ = _files(tmp_path)
    params = tmp_path / "sa.toml"
    params.write_text("coolling = 0.9\n")
    assert main(["plan", str(mesh), str(csv), "--solver", "sa", "--solver-params", str(params),
                 "-o", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert "solver.params.coolling" in err and "did you mean 'cooling'" in err
    assert not (tmp_path / "out").exists()


def test_solver_parameters_from_the_file_reach_the_solver(tmp_path, monkeypatch) -> None:
    """The file's values, completed by the defaults, are what the sequencing stage runs with."""
    import planner.pipeline.tours
    from planner.sequencing import SAParams

    seen = []
    real = planner.pipeline.tours.solve

    def spy(problem, solver, stop, seed, params):
        seen.append((solver, params))
        return real(problem, solver, stop, seed, params)

    monkeypatch.setattr(planner.pipeline.tours, "solve", spy)
    mesh, csv, cfg = _files(tmp_path)
    params = tmp_path / "sa.json"
    params.write_text('{"cooling": 0.5, "moves_per_temperature": 3}')
    assert main(["plan", str(mesh), str(csv), "--config", str(cfg), "--workers", "1",
                 "--solver", "sa", "--solver-params", str(params), "--time-limit", "0.2",
                 "-o", str(tmp_path / "out")]) == 0
    # the fixed rule's tour and every tour of the joint orientation search
    want = ("sa", SAParams(cooling=0.5, moves_per_temperature=3, t0_fraction=1.0))
    assert seen and all(call == want for call in seen)


def test_plan_with_cell_two_arms_writes_one_program_per_arm(tmp_path, capsys) -> None:
    """`probepath plan --cell two-arms`: each arm's DMIS program under its name, plan.json
    with both machines and the makespan, and a report with both."""
    box = trimesh.creation.box(extents=(400.0, 300.0, 200.0))
    box.apply_translation((0.0, 0.0, 100.0))
    mesh = tmp_path / "box.stl"
    box.export(mesh)
    csv = tmp_path / "mps.csv"
    write_mps_csv(MPSet([mp("L1", (-50, -150, 100), (0, -1, 0)),
                         mp("L2", (50, -150, 100), (0, -1, 0)),
                         mp("R1", (0, 150, 100), (0, 1, 0))]), csv)
    cfg = tmp_path / "cfg.toml"
    cfg.write_text("[cell]\nstandoff = 300.0\nsplit = \"plane\"\n")
    out = tmp_path / "out"
    assert main(["plan", str(mesh), str(csv), "--config", str(cfg), "--workers", "1",
                 "--time-limit", "0.5", "--cell", "two-arms", "-o", str(out)]) == 0
    data = json.loads((out / "plan.json").read_text())
    machines = {m["name"]: m for m in data["machines"]}
    assert sorted(machines) == ["left", "right"]
    assert sorted(machines["left"]["result"]["plan"]["sequence"]) == ["L1", "L2"]
    assert machines["right"]["result"]["plan"]["sequence"] == ["R1"]
    assert data["makespan"] == max(m["total_time"] for m in data["machines"]) > 0
    left, right = (out / "left.dms").read_text(), (out / "right.dms").read_text()
    assert left.startswith("DMISMN/") and right.startswith("DMISMN/")
    assert "L1" in left and "R1" not in left and "R1" in right
    assert not (out / "program.dms").exists()
    report = (out / "report.html").read_text()
    assert "Makespan" in report and ">left<" in report and ">right<" in report
    assert "makespan" in capsys.readouterr().out


def test_progress_into_a_log_is_a_line_per_stage_not_a_redraw_per_report() -> None:
    """Into a file or a pipe the progress writes where each stage starts and ends; on a
    terminal it draws bars."""
    import io

    from planner.cli import _Bar

    log = io.StringIO()
    bar = _Bar(log)
    for stage in ("matrix", "sequence"):
        for k in range(1000):
            bar(stage, k / 1000)
    bar("done", 1.0)  # the plan's last report: it closes the stage, it starts none
    bar.close()
    lines = log.getvalue().splitlines()
    assert len(lines) == 4 and lines[0] == "matrix ..." and lines[2] == "sequence ..."
    assert lines[1].startswith("matrix done in ") and lines[3].startswith("sequence done in ")

    cell = io.StringIO()  # a cell names each machine's stages, its last report too
    bar = _Bar(cell)
    for stage in ("A legs", "A done", "B legs", "B done", "done"):
        bar(stage, 0.5)
    bar.close()
    lines = cell.getvalue().splitlines()
    assert [line.split(" in ")[0] for line in lines] == [
        "A legs ...", "A legs done", "B legs ...", "B legs done"]

    class Terminal(io.StringIO):
        def isatty(self) -> bool:
            return True

    tty = Terminal()
    bar = _Bar(tty)
    for k in range(1000):
        bar("matrix", k / 1000)
    bar.close()
    assert "matrix" in tty.getvalue() and "|" in tty.getvalue()
    assert len(tty.getvalue()) < 20_000  # redrawn at most every 0.2 s, not 1000 times


@pytest.mark.slow(seconds=12)
def test_the_example_in_its_fixture_plans_from_the_cli_with_no_contact(tmp_path,
                                                                       capsys) -> None:
    """`probepath example --fixture` writes the sill fixture's parts and the plan command;
    planning the MPs nearest the first locator with them and the table: exit 0, the verifier
    finds no contact against body or fixture, and plan.json, the program and the report name
    every part. A bad fixture option exits 2 naming the file. (The body's nodes 10 mm apart,
    not 4: 2 s of preparation rather than 12; the verifier, which uses no nodes, judges.)"""
    import re

    from planner.io.mps import read_mps_file

    assert main(["example", "-o", str(tmp_path), "--fixture"]) == 0
    printed = capsys.readouterr().out
    command = printed.splitlines()[-1].split()
    files = [command[k + 1] for k, w in enumerate(command) if w == "--fixture"]
    table = command[command.index("--table-z") + 1]
    assert len(files) == 6 and float(table) == -400.0
    locator = trimesh.load(files[0])
    centre = locator.bounds.mean(axis=0)
    mps = read_mps_file(tmp_path / "example_mps.csv")
    near = sorted(mps, key=lambda m: float(((m.position - centre)[:2] ** 2).sum()))[:12]
    csv = tmp_path / "near.csv"
    write_mps_csv(MPSet([m.model_dump(exclude_none=True) for m in near]), csv)
    out = tmp_path / "out"
    fixture = [a for f in files for a in ("--fixture", f)]
    config = tmp_path / "config.toml"
    config.write_text("node_spacing = 10.0\n")
    assert main(["plan", str(tmp_path / "example_body.stl"), str(csv), "--table-z", table,
                 *fixture, "--config", str(config), "--time-limit", "1", "--bound-time", "1",
                 "-o", str(out)]) == 0
    data = json.loads((out / "plan.json").read_text())
    assert data["verification"]["contacts"] == []
    assert min(data["verification"]["fixture_distance"].values()) > 0
    names = [p["name"] for p in data["scene"]["fixture"]]
    assert sorted(names) == sorted(re.sub(r"\.stl$", "", f.rsplit("/", 1)[-1]) for f in files)
    program = (out / "program.dms").read_text()
    assert all(f"$$ fixture part {n}," in program for n in names)
    assert "Fixture and table" in (out / "report.html").read_text()
    capsys.readouterr()
    assert main(["plan", str(tmp_path / "example_body.stl"), str(csv), "--fixture", files[0],
                 "colour=red", "-o", str(out)]) == 2
    assert "fixture locator-1.stl: 'colour=red' is not one of" in capsys.readouterr().err

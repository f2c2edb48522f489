"""Measuring points: validation, normalisation and the CSV file."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose

from planner.errors import InputError
from planner.io.mps import read_mps_csv, write_mps_csv
from planner.points import MeasuringPoint, MPSet
from tests.scenes import mp


def test_normal_is_normalised_on_input() -> None:
    """A normal of any length is stored as a unit vector."""
    p = MeasuringPoint(**mp("S1", (1, 2, 3), (0, 3, 4)))
    assert_allclose(p.normal, [0, 0.6, 0.8])


@pytest.mark.parametrize("normal", [(0, 0, 0), (0, 0, float("nan")), (0, float("inf"), 0)])
def test_zero_or_non_finite_normal_names_the_mp(normal) -> None:
    """A zero, NaN or infinite normal is an error that names the MP and its row."""
    with pytest.raises(InputError) as err:
        MPSet([mp("S1", (0, 0, 0), (0, 0, 1)), mp("BAD7", (0, 0, 0), normal)])
    assert "mps[1]" in err.value.field and "BAD7" in str(err.value)


def test_duplicate_ids_are_refused() -> None:
    """Two MPs with one id are an error naming both rows."""
    with pytest.raises(InputError, match="duplicate id 'A'.*row 0"):
        MPSet([mp("A", (0, 0, 0), (0, 0, 1)), mp("A", (1, 0, 0), (0, 0, 1))])


def test_holes_need_a_diameter_and_slots_their_sizes() -> None:
    """Holes and threads need a diameter; slots need width, length and axis."""
    with pytest.raises(InputError, match="needs a diameter"):
        MPSet([mp("H1", (0, 0, 0), (0, 0, 1), "hole")])
    with pytest.raises(InputError, match="needs width"):
        MPSet([mp("C1", (0, 0, 0), (0, 0, 1), "circular_slot")])
    slot = MeasuringPoint(**mp("Q1", (0, 0, 0), (0, 0, 1), "square_slot"), width=10, length=20,
                          ax=1, ay=0, az=1)
    assert_allclose([slot.ax, slot.ay, slot.az], [1, 0, 0])


def test_slot_axis_along_the_normal_is_refused() -> None:
    """A slot axis parallel to the normal gives no direction in the surface."""
    with pytest.raises(InputError, match="slot axis"):
        MPSet([{**mp("C1", (0, 0, 0), (0, 0, 1), "circular_slot"), "width": 8, "length": 16,
                "ax": 0, "ay": 0, "az": 2}])


def test_unknown_type_and_non_numeric_values_name_the_field() -> None:
    """An unknown type or a text coordinate names the field."""
    with pytest.raises(InputError) as err:
        MPSet([mp("X1", (0, 0, 0), (0, 0, 1), "blob")])
    assert err.value.field.endswith(".type")
    with pytest.raises(InputError) as err:
        MPSet([{**mp("X1", (0, 0, 0), (0, 0, 1)), "x": "abc"}])
    assert err.value.field.endswith(".x")


def test_csv_round_trip_keeps_every_field(tmp_path) -> None:
    """Writing and reading the CSV gives the same MPs."""
    mps = MPSet([mp("S1", (1.5, -2, 3), (0, 0, 1)),
                 {**mp("H1", (4, 5, 6), (1, 0, 0), "hole"), "diameter": 8.5},
                 {**mp("Q1", (0, 0, 0), (0, 1, 0), "square_slot"), "width": 8, "length": 20,
                  "ax": 1, "ay": 0, "az": 0}])
    path = tmp_path / "mps.csv"
    write_mps_csv(mps, path)
    back = read_mps_csv(path)
    assert [p.model_dump() for p in back] == [p.model_dump() for p in mps]
    assert_allclose(back.positions, mps.positions)


def test_csv_missing_column_is_named(tmp_path) -> None:
    """A CSV without the k column is refused, naming it."""
    path = tmp_path / "mps.csv"
    path.write_text("id,type,x,y,z,i,j\nS1,surface,0,0,0,0,0\n")
    with pytest.raises(InputError, match="missing column.*k"):
        read_mps_csv(path)


def test_mpset_arrays_are_read_only() -> None:
    """Positions and normals of a set cannot be changed in place."""
    mps = MPSet([mp("S1", (0, 0, 0), (0, 0, 1))])
    with pytest.raises(ValueError):
        mps.positions[0, 0] = 1.0
    assert np.array_equal(mps.normals, [[0, 0, 1]])

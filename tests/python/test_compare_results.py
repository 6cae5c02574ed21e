"""scripts/compare_results.py: the reproduction gate's row comparison, legacy mode columns included."""

import csv
import importlib.util
import os

from conftest import SOURCE_DIR

spec = importlib.util.spec_from_file_location("compare_results", os.path.join(SOURCE_DIR, "scripts", "compare_results.py"))
compare = importlib.util.module_from_spec(spec)
spec.loader.exec_module(compare)

LEGACY = compare.LEGACY_MODE_COLUMNS
THESIS = ["follow", "catch", "recover", "prevent_ground_crash", "recover_distance"]
INTERCEPTOR = ["no_target", "approach", "final"]
PURSUIT = ["no_target", "standoff", "climb"]
NEW_MODES = THESIS + ["no_target", "approach", "final", "standoff", "climb"]


def new_row(times):
    """A NEW row: its pilot's modes with their times, every other mode column nan."""
    return {compare.MODE_PREFIX + m: times.get(m, "nan") for m in dict.fromkeys(NEW_MODES)}


def legacy_row(values):
    return dict(zip(LEGACY, values))


def test_an_interceptor_row_is_compared_through_its_own_phases():
    ref = legacy_row(["1.5", "4.7", "2.5", "0", "0"])  # approach filed as time_catch_s, final as time_recover_s
    good = new_row({"no_target": "1.5", "approach": "4.7", "final": "2.5"})
    assert compare.legacy_mode_diffs(("c", "0"), ref, good) == []
    swapped = new_row({"no_target": "1.5", "approach": "2.5", "final": "4.7"})
    diffs = compare.legacy_mode_diffs(("c", "0"), ref, swapped)
    assert len(diffs) == 2 and "time_catch_s -> time_in_mode_s.approach: 4.7 -> 2.5" in diffs[0], diffs


def test_a_thesis_row_keeps_its_five_modes_in_order():
    ref = legacy_row(["10", "3", "1", "0.5", "0.25"])
    assert compare.legacy_mode_diffs(("c", "1"), ref, new_row(dict(zip(THESIS, ref.values())))) == []
    moved = new_row(dict(zip(THESIS, ["10", "3", "1", "0.25", "0.5"])))
    assert len(compare.legacy_mode_diffs(("c", "1"), ref, moved)) == 2


def test_a_pilot_without_modes_then_filed_zeros_only():
    new = new_row({"no_target": "0.3", "standoff": "9", "climb": "1"})
    assert compare.legacy_mode_diffs(("c", "2"), legacy_row(["0"] * 5), new) == []
    assert len(compare.legacy_mode_diffs(("c", "2"), legacy_row(["0.3", "0", "0", "0", "0"]), new)) == 1


def test_an_error_row_has_nothing_to_compare():
    assert compare.legacy_mode_diffs(("c", "3"), legacy_row(["nan"] * 5), new_row({})) == []


def write_csv(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


def test_the_gate_fails_on_a_relabelled_phase_and_passes_on_the_correction(tmp_path):
    base = {"cell": "ic", "index": "0", "outcome": "caught", "wall_time_s": "1"}
    write_csv(tmp_path / "ref.csv", [{**base, **legacy_row(["1", "4.7", "2.5", "0", "0"])}])
    write_csv(tmp_path / "ok.csv", [{**base, **new_row({"no_target": "1", "approach": "4.7", "final": "2.5"})}])
    write_csv(tmp_path / "bad.csv", [{**base, **new_row({"no_target": "1", "approach": "2.5", "final": "4.7"})}])
    assert compare.main(["x", str(tmp_path / "ref.csv"), str(tmp_path / "ok.csv")]) == 0
    assert compare.main(["x", str(tmp_path / "ref.csv"), str(tmp_path / "bad.csv")]) == 1

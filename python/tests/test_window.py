"""window() gives window.json's fields and window.csv's columns of the CLI's `window` for
the same scenario (a 3 x 3 grid of the solid landing), for 1 and 2 threads alike, and with
the guided law (a 2 x 2 grid of the guided solid landing); a spatial solid-motor scenario's
window (a 3 x 3 grid of the spatial solid landing) likewise, its guided law refused."""
import csv
import json

import numpy as np
import pytest

import unthrottled as u
from conftest import ROOT, SCENARIOS, read_json, run_cli


def small_window_of(folder, file):
    """`file` (in scenarios/) on a 3 x 3 window grid, its motor file named absolutely, written
    into `folder` and run by the CLI's `window`: the scenario and the output folder."""
    fields = u.scenario_dict(SCENARIOS / file)
    fields["motor"]["file"] = str(ROOT / "data" / "motors" / "AeroTech_G25.eng")
    fields["window"]["ignition_points"] = 3
    fields["window"]["thrust_points"] = 3
    path = folder / "small.json"
    path.write_text(json.dumps(fields, indent=1))
    run_cli("window", path, "--out", folder / "out")
    return u.scenario(fields, source=str(path)), folder / "out"


@pytest.fixture(scope="module")
def small_window(tmp_path_factory):
    return small_window_of(tmp_path_factory.mktemp("window"), "solid_landing.yaml")


@pytest.fixture(scope="module")
def small_spatial_window(tmp_path_factory):
    return small_window_of(tmp_path_factory.mktemp("spatial_window"), "spatial_solid_landing.yaml")


@pytest.mark.parametrize("window, model", [("small_window", None), ("small_spatial_window", "spatial")])
def test_window_equals_window_json_and_csv(request, window, model):
    s, out = request.getfixturevalue(window)
    w = u.window(s, threads=1)
    assert w.to_dict() == read_json(out / "window.json")
    assert w.to_dict().get("model") == model
    with open(out / "window.csv") as f:
        rows = list(csv.DictReader(f))
    assert list(w.cells) == list(rows[0])
    assert w.cells["law"] == [r["law"] for r in rows]
    assert w.cells["stop"] == [r["stop"] for r in rows]
    for column, values in w.cells.items():
        if column in ("law", "stop"):
            continue
        assert values.dtype == np.float64 and values.shape == (len(rows),)
        np.testing.assert_array_equal(values, [float(r[column]) for r in rows])
    assert w.laws.oscillatory.cells == 9 and len(rows) == 18


def test_window_cells_do_not_depend_on_the_thread_count(small_window):
    s, _ = small_window
    one, two = u.window(s, threads=1), u.window(s, threads=2)
    assert one.to_dict() == two.to_dict()
    for column in one.cells:
        np.testing.assert_array_equal(np.asarray(one.cells[column]), np.asarray(two.cells[column]))


def test_window_without_a_motor_raises_input_error():
    with pytest.raises(u.InputError, match="window needs a motor section"):
        u.window(u.load_scenario(SCENARIOS / "paper_landing.yaml"))


def test_guided_window_equals_window_guided(tmp_path):
    fields = u.scenario_dict(SCENARIOS / "solid_landing_guided.yaml")
    fields["motor"]["file"] = str(ROOT / "data" / "motors" / "AeroTech_G25.eng")
    fields["window"]["ignition_points"] = 2
    fields["window"]["thrust_points"] = 2
    path = tmp_path / "solid_guided_small.json"
    path.write_text(json.dumps(fields, indent=1))
    run_cli("window", path, "--guided", "--out", tmp_path / "out")
    w = u.window(u.scenario(fields, source=str(path)), threads=2, guided=True)
    assert w.to_dict() == read_json(tmp_path / "out" / "window.json")
    assert list(w.to_dict()["laws"]) == ["oscillatory", "plain", "guided"]
    with open(tmp_path / "out" / "window.csv") as f:
        rows = list(csv.DictReader(f))
    np.testing.assert_array_equal(w.cells["px"], [float(r["px"]) for r in rows])


def test_spatial_window_guided_raises_input_error(small_spatial_window):
    s, _ = small_spatial_window
    with pytest.raises(u.InputError, match="window --guided: the guided and oracle laws are not available yet"):
        u.window(s, guided=True)

"""Run folder: VTU frames read by an independent reader (meshio), probes.csv, summary.json."""
import json

import numpy as np
import pytest

import lisse
from lisse.io import read_pvd

meshio = pytest.importorskip("meshio")


def test_vtu_frames_read_by_meshio(small_run):
    out, res = small_run
    entries = read_pvd(out / "particles.pvd")
    assert len(entries) == 6  # the initial frame + 5
    times = [t for t, _ in entries]
    assert times[0] == 0.0 and times[-1] == pytest.approx(0.05)
    assert np.all(np.diff(times) > 0)
    s = res.summary
    for _, f in entries:
        m = meshio.read(f)
        n = s["n_fluid"] + s["n_boundary"]
        assert m.points.shape == (n, 3)
        for name in ("velocity", "density", "pressure", "kind", "id"):
            assert name in m.point_data
        assert m.point_data["velocity"].shape == (n, 3)
        assert set(np.unique(m.point_data["kind"])) == {0, 1}
        assert np.all(np.isfinite(m.point_data["pressure"]))
        assert np.all(m.point_data["density"] > 900)
    # the last frame matches the final state of the run, particle by particle
    m = meshio.read(entries[-1][1])
    ps = res.system.particles
    order = ps.by_id()
    assert np.array_equal(np.ravel(m.point_data["id"]), ps.id[order])
    assert np.allclose(m.points[:, :2], ps.x[order, :2], rtol=0, atol=0)


def test_probes_csv_and_summary(small_run):
    out, res = small_run
    lines = (out / "probes.csv").read_text().splitlines()
    assert lines[0] == "t,bottom"
    assert len(lines) > 10
    s = json.loads((out / "summary.json").read_text())
    for key in ("case", "dim", "n_fluid", "n_boundary", "steps", "t_end", "wall_s", "us_per_particle_step",
                "n_escaped", "threads", "lisse_version"):
        assert key in s
    assert s["case"] == "hydrostatic" and s["dim"] == 2 and s["n_fluid"] == 15 * 15
    assert s["us_per_particle_step"] > 0


def test_load_run(small_run):
    out, res = small_run
    run = lisse.load_run(out)
    assert run.summary["steps"] == res.summary["steps"]
    assert np.allclose(run.probes["t"], res.probes["t"])
    assert np.allclose(run.probes["bottom"], res.probes["bottom"], rtol=1e-9)
    f = run.frame(-1)
    assert f["x"].shape == (res.summary["n_fluid"] + res.summary["n_boundary"], 2)
    assert f["v"].shape[1] == 2 and f["t"] == pytest.approx(0.05)
    f0 = run.frame(0)
    assert np.all(f0["v"] == 0.0)
    with pytest.raises(FileNotFoundError):
        lisse.load_run(out / "nothing")


@pytest.mark.parametrize("name, field", [("sod", "energy"), ("heat-1d", "temperature")])
def test_1d_frames_with_their_extra_fields(tmp_path, name, field):
    case = lisse.builtin_case(name, t_end=lisse.builtin_case(name).t_end / 10)
    res = lisse.Simulation(case).run(tmp_path / name)
    entries = read_pvd(tmp_path / name / "particles.pvd")
    m = meshio.read(entries[-1][1])
    ps = res.system.particles
    order = ps.by_id()
    assert np.allclose(m.points[:, 0], ps.x[order, 0], rtol=0, atol=0)
    assert np.all(m.points[:, 1:] == 0.0)
    key = {"energy": "e", "temperature": "T"}[field]
    assert np.array_equal(np.ravel(m.point_data[field]), ps.fields[key][order])
    assert key in lisse.load_run(tmp_path / name).frame(-1)

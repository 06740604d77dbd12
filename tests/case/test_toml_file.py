"""Case files: the TOML form builds the same Case as Python; bad files give one clear error."""
import subprocess
import sys
from pathlib import Path

import pytest

import lisse
from lisse.case import CaseError, case_from_dict, load_case

EXAMPLE = Path(lisse.__file__).parent / "cases" / "dam-break.toml"


def test_builtin_file_loads():
    assert load_case(EXAMPLE) == lisse.builtin_case("dam-break")
    assert load_case(EXAMPLE).name == "dam-break"


BASE = {"dim": 2, "dp": 0.1, "t_end": 0.1, "fluid": [{"box": {"lo": [0, 0], "hi": [1, 1]}}],
        "wall": [{"tank": {"lo": [0, 0], "hi": [2, 2]}}]}


def with_(**changes):
    d = {**BASE, **changes}
    return {k: v for k, v in d.items() if v is not None}


@pytest.mark.parametrize("data,words", [
    (with_(colour="red"), ["colour", "unknown"]),
    (with_(dp=-1), ["dp", "-1", "> 0"]),
    (with_(dp="small"), ["dp", "small", "number"]),
    (with_(t_end=0), ["t_end", "0"]),
    (with_(dp=float("nan")), ["dp", "nan"]),
    (with_(kernel="spline"), ["kernel", "spline", "wendland_c2"]),
    (with_(dim=4), ["dim", "4"]),
    (with_(fluid=[]), ["fluids", "at least one"]),
    (with_(fluid=[{"box": {"lo": [0, 0], "hi": [1]}}]), ["fluid[0].box.hi", "2 numbers"]),
    (with_(fluid=[{"box": {"lo": [1, 1], "hi": [0, 0]}}]), ["fluid[0].box", "hi must exceed lo"]),
    (with_(fluid=[{"sphere": {}}]), ["fluid[0].sphere", "unknown key"]),
    (with_(wall=[{"tank": {"lo": [0, 0]}}]), ["wall[0].tank.hi", "missing"]),
    (with_(probe=[{"kind": "thermometer", "name": "x"}]), ["probe[0].kind", "thermometer", "surge_front"]),
    (with_(probe=[{"kind": "wall_pressure", "name": "p"}]), ["probe[0].at", "missing"]),
    (with_(gravity=[0, "down"]), ["gravity[1]", "down"]),
    (with_(dp=None), ["dp", "missing"]),
])
def test_bad_case_names_field_and_value(data, words):
    with pytest.raises(CaseError) as e:
        case_from_dict(data)
    for w in words:
        assert w in str(e.value), str(e.value)


def test_bad_files_through_the_command_line(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("dim = 2\ndp = [\n")
    for target, word in ((bad, "not valid TOML"), (tmp_path / "missing.toml", "no such case file")):
        r = subprocess.run([sys.executable, "-m", "lisse", "run", str(target), "--out", str(tmp_path / "o")],
                           capture_output=True, text=True, timeout=120)
        assert r.returncode == 2 and word in r.stderr and "Traceback" not in r.stderr


def test_a_case_file_runs(tmp_path):
    f = tmp_path / "tiny.toml"
    f.write_text(EXAMPLE.read_text().replace("dp = 0.0175", "dp = 0.1").replace("t_end = 1.5", "t_end = 0.02"))
    r = subprocess.run([sys.executable, "-m", "lisse", "run", str(f), "--out", str(tmp_path / "o"), "--quiet",
                        "--set", "t_end=0.01"], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    run = lisse.load_run(tmp_path / "o")
    assert run.summary["case"] == "dam-break" and run.summary["dp"] == 0.1
    assert run.summary["t_end"] == pytest.approx(0.01)


@pytest.mark.parametrize("name", sorted(lisse.BUILTIN))
def test_show_round_trips(name, tmp_path):
    r = subprocess.run([sys.executable, "-m", "lisse", "cases", "--show", name], capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 0, r.stderr
    f = tmp_path / "c.toml"
    f.write_text(r.stdout)
    assert load_case(f) == lisse.builtin_case(name)


def test_dotted_overrides_reach_any_field():
    from lisse.case import apply_overrides

    case = apply_overrides(lisse.builtin_case("drop-splash"),
                           ["dp=0.01", "fluid.1.velocity=[0.5, -3]", "fluid.1.circle.radius=0.04",
                            "wall.0.tank.hi=[1.0, 1.5]", "probe.0.min_fraction=0.3", "kernel=cubic"])
    assert case.dp == 0.01 and case.kernel == "cubic"
    assert case.fluids[1].velocity == (0.5, -3.0) and case.fluids[1].shape.radius == 0.04
    assert case.walls[0].body.hi == (1.0, 1.5) and case.probes[0].min_fraction == 0.3
    for bad, words in (("fluid.5.velocity=[0,0]", ["fluid.5", "has 2"]), ("nope.x=1", ["nope", "not in the case"]),
                       ("dp", ["key=value"]), ("fluid.0.box.lo=[0]", ["fluid[0].box.lo", "2 numbers"]),
                       ("dp=0", ["dp", "> 0"])):
        with pytest.raises(CaseError) as e:
            apply_overrides(lisse.builtin_case("drop-splash"), [bad])
        for w in words:
            assert w in str(e.value), str(e.value)


def test_frame_options_from_toml_and_back(tmp_path):
    from lisse.case import case_to_toml

    case = case_from_dict({**BASE, "frame_fields": ["pressure", "velocity"], "frame_format": "vtu",
                           "frame_precision": "double", "frame_compression": 0})
    assert case.frame_fields == ("pressure", "velocity") and case.frame_format == "vtu"
    f = tmp_path / "c.toml"
    f.write_text(case_to_toml(case))
    assert load_case(f) == case
    with pytest.raises(CaseError) as e:
        case_from_dict({**BASE, "frame_fields": "pressure"})
    assert "frame_fields" in str(e.value) and "list" in str(e.value)

"""Runs that survive: bit-identical resume, SIGINT/SIGTERM/SIGKILL, blow-up detection, full disk."""
import errno
import json
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

import lisse
from lisse.errors import BlowUp, Interrupted, OutputError
from lisse.io.checkpoint import read_checkpoint
from lisse.simulation import Simulation

SMALL = dict(dp=1 / 15, t_end=0.4, checkpoint_every=0.1, frames=8)
LONG = dict(dp=1 / 15, t_end=3.0, checkpoint_every=0.1, frames=8)  # long enough to be killed mid-run


def final_fields(folder):
    fields, meta, _ = read_checkpoint(folder / "checkpoint.h5")
    order = np.argsort(fields["id"])
    return {k: v[order] for k, v in fields.items()}, meta


def assert_same_state(a, b):
    fa, ma = a
    fb, mb = b
    assert ma["t"] == mb["t"] and ma["step"] == mb["step"]
    for k in ("x", "v", "rho", "id", "kind"):
        assert np.array_equal(fa[k], fb[k]), k


@pytest.fixture(scope="module")
def unbroken(tmp_path_factory):
    out = tmp_path_factory.mktemp("unbroken") / "run"
    Simulation(lisse.builtin_case("hydrostatic", **SMALL)).run(out)
    return out


def test_resume_is_bit_identical(unbroken, tmp_path, interrupt_at):
    out = tmp_path / "run"
    case = lisse.builtin_case("hydrostatic", **SMALL)
    with pytest.raises(Interrupted) as e:
        Simulation(case).run(out, callbacks=[interrupt_at(0.23)])
    assert e.value.exit_code == 128 + signal.SIGINT and "--resume" in str(e.value)
    assert 0.2 < read_checkpoint(out / "checkpoint.h5")[1]["t"] < SMALL["t_end"]
    Simulation(case, threads=1).run(out, resume=True)
    assert_same_state(final_fields(out), final_fields(unbroken))
    # probes continue without gaps or duplicates
    t_res = lisse.load_run(out).probes["t"]
    t_ref = lisse.load_run(unbroken).probes["t"]
    assert np.array_equal(t_res, t_ref)
    assert np.array_equal(lisse.load_run(out).probes["bottom"], lisse.load_run(unbroken).probes["bottom"])
    # frames: the unbroken run's times, plus the frame written at the stop
    times = lisse.load_run(out).times
    assert np.all(np.diff(times) > 0)
    assert set(lisse.load_run(unbroken).times) <= set(times)


def cli(*args, **kw):
    return subprocess.Popen([sys.executable, "-m", "lisse", *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, **kw)


def sets():
    return [a for k, v in LONG.items() for a in ("--set", f"{k}={v}")]


@pytest.fixture(scope="module")
def unbroken_long(tmp_path_factory):
    out = tmp_path_factory.mktemp("unbroken_long") / "run"
    Simulation(lisse.builtin_case("hydrostatic", **LONG)).run(out)
    return out


def wait_for(path, proc, timeout=300):
    t0 = time.time()
    while not path.exists():
        assert proc.poll() is None, proc.communicate()
        assert time.time() - t0 < timeout
        time.sleep(0.05)


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGKILL])
def test_killed_run_resumes_to_the_same_state(unbroken_long, tmp_path, sig):
    out = tmp_path / "run"
    p = cli("run", "hydrostatic", *sets(), "--out", str(out), "--quiet", "--threads", "1")
    wait_for(out / "checkpoint.h5", p)
    p.send_signal(sig)
    _, err = p.communicate(timeout=300)
    if sig == signal.SIGTERM:
        assert p.returncode == 128 + signal.SIGTERM, err
        assert "--resume" in err and "Traceback" not in err
    else:
        assert p.returncode == -signal.SIGKILL
    meta = read_checkpoint(out / "checkpoint.h5")[1]
    assert meta["t"] < LONG["t_end"]
    r = subprocess.run([sys.executable, "-m", "lisse", "run", "hydrostatic", *sets(), "--out", str(out), "--quiet",
                        "--resume"], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    assert_same_state(final_fields(out), final_fields(unbroken_long))
    assert lisse.load_run(out).summary["steps"] == lisse.load_run(unbroken_long).summary["steps"]


def test_unstable_case_stops_with_a_diagnostic(tmp_path):
    out = tmp_path / "run"
    case = lisse.builtin_case("hydrostatic", dp=1 / 15, t_end=2.0, c0=1.5)  # c0 far too small
    with pytest.raises(BlowUp) as e:
        Simulation(case).run(out)
    msg = str(e.value)
    assert "blew up" in msg and "last_good.h5" in msg
    report = json.loads((out / "blowup.json").read_text())
    assert report["cause"] and report["t"] > 0
    fields, meta, _ = read_checkpoint(out / "last_good.h5")
    assert meta["t"] < report["t"]
    assert np.all(np.isfinite(fields["x"])) and np.all(np.isfinite(fields["rho"]))
    # through the command line: the pre-flight check refuses it (Mach number); forced, it blows up
    args = [sys.executable, "-m", "lisse", "run", "hydrostatic", "--set", "dp=0.0667", "--set", "t_end=2",
            "--set", "c0=1.5", "--out", str(tmp_path / "cli"), "--quiet"]
    r = subprocess.run(args, capture_output=True, text=True, timeout=600)
    assert r.returncode == 2 and "Mach" in r.stderr
    r = subprocess.run(args + ["--force"], capture_output=True, text=True, timeout=600)
    assert r.returncode == 3 and "Traceback" not in r.stderr and "blew up" in r.stderr


def test_a_run_too_large_to_copy_points_at_its_latest_checkpoint(tmp_path, monkeypatch):
    """Fields larger than the backend's copy limit are not copied in memory every 50 steps; the
    blow-up message gives the latest checkpoint (written from a healthy state) instead."""
    import lisse.backends.cpu as cpu

    monkeypatch.setattr(cpu, "GOOD_COPY_MAX_BYTES", 0)
    out = tmp_path / "run"
    case = lisse.builtin_case("hydrostatic", dp=1 / 15, t_end=2.0, c0=1.5, checkpoint_every=0.05)
    sim = Simulation(case)
    with pytest.raises(BlowUp) as e:
        sim.run(out)
    msg = str(e.value)
    assert sim.system.backend._good is None and not (out / "last_good.h5").exists()
    assert "latest checkpoint" in msg and "checkpoint.h5" in msg
    meta = read_checkpoint(out / "checkpoint.h5")[1]
    report = json.loads((out / "blowup.json").read_text())
    assert meta["t"] == sim.checkpoint_t < report["t"]


def test_full_disk_gives_a_clear_error_and_keeps_the_checkpoint(tmp_path, monkeypatch):
    import lisse.io.atomic as atomic

    out = tmp_path / "run"
    case = lisse.builtin_case("hydrostatic", **SMALL)
    real = atomic.write_bytes

    def failing(path, data):
        if str(path).endswith((".vtu", ".xdmf")) and (out / "checkpoint.h5").exists():
            raise OSError(errno.ENOSPC, "No space left on device", str(path))
        return real(path, data)

    monkeypatch.setattr(atomic, "write_bytes", failing)
    with pytest.raises(OutputError) as e:
        Simulation(case).run(out)
    assert "No space left on device" in str(e.value) and "checkpoint.h5" in str(e.value)
    fields, meta, _ = read_checkpoint(out / "checkpoint.h5")  # still readable
    assert meta["t"] > 0


def test_existing_run_folder_is_not_overwritten(tmp_path):
    out = tmp_path / "run"
    out.mkdir()
    (out / "summary.json").write_text("{}")
    r = subprocess.run([sys.executable, "-m", "lisse", "run", "hydrostatic", "--out", str(out)], capture_output=True,
                       text=True, timeout=120)
    assert r.returncode == 2 and "--overwrite" in r.stderr
    assert (out / "summary.json").read_text() == "{}"


@pytest.mark.parametrize("name, overrides, extra", [
    ("sod", dict(dp=0.0028, checkpoint_every=0.05), ("e", "h")),  # gas scheme: energy and adaptive h
    ("taylor-green", dict(dp=0.05, t_end=0.2, checkpoint_every=0.05), ()),  # periodic, transport velocity
    ("heat-1d", dict(checkpoint_every=1.0), ("T",)),  # conduction
    ("floating-box", dict(dp=0.02, t_end=0.2, checkpoint_every=0.05, probe_every=0.01), ()),  # a rigid body
])
def test_resume_is_bit_identical_for_every_scheme(tmp_path, name, overrides, extra, interrupt_at):
    case = lisse.builtin_case(name, **overrides)
    Simulation(case).run(tmp_path / "unbroken")
    out = tmp_path / "broken"
    with pytest.raises(Interrupted):
        Simulation(case).run(out, callbacks=[interrupt_at(0.55 * case.t_end)])
    Simulation(case, threads=1).run(out, resume=True)
    a, b = final_fields(out), final_fields(tmp_path / "unbroken")
    assert_same_state(a, b)
    for k in extra:
        assert np.array_equal(a[0][k], b[0][k]), k
    assert a[1]["bodies"] == b[1]["bodies"]  # the bodies' state (position, orientation, momenta, forces)
    if a[1]["bodies"]:
        ra, rb = lisse.load_run(out).bodies, lisse.load_run(tmp_path / "unbroken").bodies
        assert set(rb["t"]) <= set(ra["t"]) and np.array_equal(ra["y"][np.isin(ra["t"], rb["t"])], rb["y"])

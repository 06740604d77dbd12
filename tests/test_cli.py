"""The command line: runs a case, overrides fields, rejects bad input with exit code 2."""
import json
import subprocess
import sys

import pytest


def lisse(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "lisse", *args], capture_output=True, text=True, cwd=cwd, timeout=600)


def test_cases_lists_builtins():
    r = lisse("cases")
    assert r.returncode == 0
    assert "hydrostatic" in r.stdout and "dam-break" in r.stdout
    from lisse import BUILTIN, builtin_case

    lines = r.stdout.splitlines()
    assert [ln.split()[0] for ln in lines] == list(BUILTIN)
    starts = {ln.index(builtin_case(ln.split()[0]).description) for ln in lines}
    assert len(starts) == 1  # the descriptions in one column, however long the names


def test_run_with_overrides(tmp_path):
    out = tmp_path / "db"
    r = lisse("run", "dam-break", "--set", "dp=0.1", "--set", "t_end=0.02", "--set", "kernel=cubic",
              "--set", "coef_sound=15", "--set", "alpha=0.05", "--set", "cfl=0.15", "--out", str(out),
              "--threads", "1", "--quiet")
    assert r.returncode == 0, r.stderr
    assert r.stderr == ""  # --quiet and not a terminal: nothing printed
    s = json.loads((out / "summary.json").read_text())
    assert s["dp"] == 0.1 and s["kernel"] == "cubic" and s["cfl"] == 0.15 and s["alpha"] == 0.05
    assert s["threads"] == 1
    assert s["c0"] == pytest.approx(15 * (9.81 * 2.0) ** 0.5)
    # an existing run folder is not overwritten
    r = lisse("run", "dam-break", "--set", "dp=0.1", "--set", "t_end=0.02", "--out", str(out), "--quiet")
    assert r.returncode == 2 and "--overwrite" in r.stderr


@pytest.mark.parametrize("args,words", [
    (["run", "nosuchcase"], ["nosuchcase", "dam-break"]),
    (["run", "dam-break", "--set", "dp=-0.1"], ["dp", "-0.1", "> 0"]),
    (["run", "dam-break", "--set", "dp=abc"], ["dp", "abc"]),
    (["run", "dam-break", "--set", "kernel=nope"], ["kernel", "nope", "wendland_c2"]),
    (["run", "dam-break", "--set", "colour=red"], ["colour", "allowed"]),
    (["run", "dam-break", "--set", "t_end=nan"], ["t_end", "nan"]),
    (["run", "dam-break", "--set", "cfl=3"], ["cfl", "3"]),
    (["run", "dam-break", "--threads", "999"], ["threads", "999"]),
])
def test_bad_input_is_one_clear_line(args, words, tmp_path):
    r = lisse(*args, "--out", str(tmp_path / "x"), cwd=tmp_path) if args[0] == "run" else lisse(*args)
    assert r.returncode == 2
    assert "Traceback" not in r.stderr
    for w in words:
        assert w in r.stderr

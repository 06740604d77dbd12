"""`lisse validate --quick` (the CI run of the validation report): every case, every metric
passing at the quick resolutions, a report listing every case, figures with content."""
import subprocess
import sys

import pytest

from lisse.validate.runner import CASES
from lisse.validate.runner import validate

pytestmark = pytest.mark.first  # the longest file: started first (tests/conftest.py)


# The longest quick cases (floating-box-3d about 3 min on 2 cores, these others 0.5 min each),
# started first: a fresh folder has no earlier wall times for validate to order them by.
LONGEST = ("floating-box-3d", "dam-break-lobovsky-dfsph", "dam-break-lobovsky-iisph", "floating-box", "dam-break-3d")


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    out = tmp_path_factory.mktemp("validation")
    names = sorted(CASES, key=lambda n: LONGEST.index(n) if n in LONGEST else len(LONGEST))
    return out, validate(names, quick=True, out=out, jobs=2)  # two worker processes, as `lisse validate --jobs 2`


def test_every_metric_passes_at_the_quick_resolutions(report):
    _, outcomes = report
    failed = [(o.case, m.name, m.value) for o in outcomes for m in o.metrics if not m.passed]
    assert not failed, failed


def test_report_lists_every_case_with_its_figures(report, assert_picture):
    out, outcomes = report
    md = (out / "report.md").read_text()
    page = (out / "report.html").read_text()
    assert {o.case for o in outcomes} == set(CASES)
    for o in outcomes:
        assert f"## {o.case}" in md and f"<h2>{o.case}</h2>" in page
        assert o.figures
        for f in o.figures:
            assert f"figures/{f.name}" in md and f"figures/{f.name}" in page
            assert_picture(f)
    assert "Machine:" in md and "numba" in md


def test_unknown_case_is_one_line_and_exit_2(tmp_path):
    r = subprocess.run([sys.executable, "-m", "lisse", "validate", "nosuch", "--out", str(tmp_path)],
                       capture_output=True, text=True)
    assert r.returncode == 2 and "nosuch" in r.stderr and "Traceback" not in r.stderr


def test_bad_jobs_is_one_line_and_exit_2(tmp_path):
    r = subprocess.run([sys.executable, "-m", "lisse", "validate", "heat-1d", "--jobs", "0", "--out", str(tmp_path)],
                       capture_output=True, text=True)
    assert r.returncode == 2 and "jobs" in r.stderr and "0" in r.stderr and "Traceback" not in r.stderr


def test_cases_in_one_process_and_in_two_give_the_same_metrics(tmp_path):
    one = validate(["heat-1d", "couette"], quick=True, out=tmp_path / "one")
    two = validate(["heat-1d", "couette"], quick=True, out=tmp_path / "two", jobs=2)
    assert [o.case for o in two] == ["heat-1d", "couette"]  # in the order asked, whichever finished first
    assert [[m.value for m in o.metrics] for o in one] == [[m.value for m in o.metrics] for o in two]


def test_validating_one_case_again_keeps_the_others(report):
    out, outcomes = report
    again = validate(["heat-1d"], quick=True, out=out)
    assert [o.case for o in again] == ["heat-1d"]
    md = (out / "report.md").read_text()
    for case in CASES:
        assert f"## {case}" in md, case


def test_in_two_processes_the_convergence_study_waits_for_the_dam_break_it_reuses(tmp_path):
    """validate/runner.py's AFTER: with jobs, the convergence study starts once the dam break has
    finished and reuses its run at the same dp instead of running it again."""
    outcomes = validate(["convergence", "dam-break"], quick=True, out=tmp_path, jobs=2)
    assert [o.case for o in outcomes] == ["convergence", "dam-break"]
    runs = {p.name for p in (tmp_path / "runs").iterdir()}
    assert "dam-break" in runs and "dam-break-dp0.035" not in runs  # the quick dam break's dp, reused
    assert {"dam-break-dp0.07", "dam-break-dp0.05"} <= runs

"""The wall-treatment registry, and the seams it keeps: no scheme or treatment name is compared
as a string in the System, the Simulation or the integrators."""
import re
from pathlib import Path

import lisse
from lisse.boundaries import BOUNDARIES, WallTreatment
from lisse.schemes import SCHEMES

SRC = Path(lisse.__file__).parent


def test_the_registry_lists_the_four_treatments():
    assert list(BOUNDARIES) == ["dynamic", "ghost", "repulsive", "mirror"]
    for name, cls in BOUNDARIES.items():
        assert cls.name == name and issubclass(cls, WallTreatment)


def test_no_scheme_or_treatment_name_is_a_string_in_the_core():
    """A name compared (==, !=), tested for membership or used as a key; a particle field that
    shares a name (the no-slip offsets `mirror`) is no test of the treatment."""
    names = set(SCHEMES) | set(BOUNDARIES)
    files = [SRC / "system.py", SRC / "simulation.py"] + sorted((SRC / "integrators").glob("*.py"))
    for f in files:
        text = f.read_text()
        for name in names:
            q = rf"[\"']{name}[\"']"
            patterns = [rf"[=!]=\s*{q}", rf"{q}\s*[=!]=", rf"{q}\s+(not\s+)?in\b", rf"\bin\s*[\(\[\{{][^)\]}}]*{q}",
                        rf"\[{q}\]", rf"get\({q}"]
            hits = [m.group(0) for p in patterns for m in re.finditer(p, text)]
            assert not hits, f"{f.name} tests {name!r} as a string: {hits}"


def test_the_seam_test_would_catch_a_string_test():
    """The patterns above find the comparisons the System used to make."""
    old = 'if case.scheme == "gas":\n    ghost = "ghost" in treatments\n    x = (w.boundary or b) == "mirror"'
    names = ["gas", "ghost", "mirror"]
    for name in names:
        q = rf"[\"']{name}[\"']"
        assert re.search(rf"[=!]=\s*{q}", old) or re.search(rf"{q}\s+(not\s+)?in\b", old)


def test_each_case_builds_only_the_treatments_it_uses():
    from lisse.system import treatments_of

    case = lisse.builtin_case("dam-break", dp=0.1, t_end=0.1, boundary="ghost")
    assert [t.name for t in treatments_of(case)] == ["ghost"]
    assert [t.name for t in treatments_of(lisse.builtin_case("hydrostatic"))] == ["dynamic"]

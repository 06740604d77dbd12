import pytest

import lisse


@pytest.fixture(scope="session")
def small_run(tmp_path_factory):
    """A short, coarse hydrostatic run written to disk, shared by the output tests."""
    out = tmp_path_factory.mktemp("run") / "hydrostatic"
    res = lisse.run("hydrostatic", out=out, dp=1 / 15, t_end=0.05, frames=5)
    return out, res

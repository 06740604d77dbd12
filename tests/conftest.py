import os
import signal

import numba
import numpy as np
import pytest

import lisse
from lisse.callbacks import Callback


def pytest_configure(config):
    """Under pytest-xdist (`-n N`), each worker's compiled loops get its share of the cores."""
    workers = int(os.environ.get("PYTEST_XDIST_WORKER_COUNT", "1"))
    if workers > 1:
        numba.set_num_threads(max(1, numba.config.NUMBA_NUM_THREADS // workers))


def pytest_collection_modifyitems(items):
    """The tests marked `first` (the quick validation report, a third of the suite's time) start
    first: with `--dist loadfile --no-loadscope-reorder` their file is the first a worker takes,
    while the others share the rest (xdist's own order, by tests a file, started it last)."""
    items.sort(key=lambda item: item.get_closest_marker("first") is None)  # stable: the rest in order


class InterruptAt(Callback):
    """Sends this process SIGINT once the run passes t_stop, as a user pressing Ctrl-C would."""

    def __init__(self, t_stop):
        self.t_stop = t_stop
        self.sent = False

    def after_step(self, sim):
        if sim.t >= self.t_stop and not self.sent:
            self.sent = True
            os.kill(os.getpid(), signal.SIGINT)


@pytest.fixture
def interrupt_at():
    """The InterruptAt callback class: `callbacks=[interrupt_at(t)]` stops a run as Ctrl-C at t."""
    return InterruptAt


@pytest.fixture(scope="session")
def small_run(tmp_path_factory):
    """A short, coarse hydrostatic run written to disk, shared by the output tests."""
    out = tmp_path_factory.mktemp("run") / "hydrostatic"
    res = lisse.run("hydrostatic", out=out, dp=1 / 15, t_end=0.05, frames=5)
    return out, res


def _assert_picture(path, min_colours=20):
    """A readable PNG/GIF with content: many colours, and no colour covering almost everything."""
    from PIL import Image

    with Image.open(path) as im:
        im.verify()
    with Image.open(path) as im:
        rgb = np.asarray(im.convert("RGB"))
    assert rgb.shape[0] > 100 and rgb.shape[1] > 100
    colours, counts = np.unique(rgb.reshape(-1, 3), axis=0, return_counts=True)
    assert len(colours) >= min_colours, len(colours)
    assert counts.max() < 0.99 * counts.sum()  # not a blank canvas: over 1 % of the pixels drawn


@pytest.fixture
def assert_picture():
    return _assert_picture

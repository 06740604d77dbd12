"""Verlet neighbour list: the pairs within the support plus a skin, kept for several steps
(Verlet 1967; Allen & Tildesley 1987, section 5.3.1).

Each pair is listed once: particle i lists the particles j > i (in the sorted order) within
(1 + skin) x the support radius of it, found through the cell list when the list is built; as
long as no particle has moved more than half the skin since then, every pair now within the
support is on the list, and the pair loops test the distance of the listed pairs only. The list is
rebuilt (and the particles sorted by cell again) when a particle has moved further. A loop over
the list computes each pair's terms once and adds them to both particles; `bounds` and `spill`
say how its rows can be shared among threads without two threads writing the same particle.

Why: the cell rows a 2D search reads hold about 2.5 times the particles within the support,
and testing those candidates, with a branch that mispredicts about half the time, was about a
third of the WCSPH loop. The skin trades the list's length against how often it is built;
measured on the dam break at dp = 0.0175 m (1 thread, CPU time per step over the first 0.6 s
and 1.2 s, rates plus builds, with a list of both directions of each pair): skin 0.02 5.7 ms,
0.035 5.5, 0.05 5.5-5.8, 0.1 5.7-6.0, 0.2 6.5, 0.3 6.8, against 6.6-7.1 ms for cell rows with a
sort at every step. With 0.05 the list holds about 1.05 times the pairs within the support and
is built every 4 to 6 steps.

The cell list stays valid between builds for any search of radius up to the support: its cells
are sized for (1 + skin) x the support (see System), and a particle is at most skin / 2 x the
support from where its cell was taken. So the other compiled loops keep using cell rows.

Wall-wall pairs are left out: they do nothing in the loops that use the list. Storage: the
rows end to end, each neighbour as the step from the one before it (from i for the first) in a
uint16, or in three where the step is 2^16 or more (the first neighbour in the cell rows a
layer ahead, in a large 3D grid: a few a row); GROW = 1.1 times that allocated, int64 offsets
and int32 counts. The rows are filled a chunk of CHUNK rows at a time into scratch rows of
equal room (int32, so a chunk fills in one branch-free pass with no counting pass first) and
then packed. In the 3D dam break at dp = 0.02 m (176,786 particles, 22 pairs a row on
average): rows with room for the longest row took 424 bytes a particle, int32 rows end to end
144, steps in uint16 ...

Listing each pair once halves the list and the pair terms computed: the WCSPH rates of the dam
break (dp = 0.0175 m, t = 0.3 s, 8,055 particles, 1 thread, best of 5 x 100) took 1.56-1.67 ms
against 2.37-2.53 ms over a list of both directions (97,559 pairs against 195,118).

Sharing among threads: the rows are cut into blocks of equal pairs (`bounds`), and `spill[b]`
says how many particles past its end block b's rows reach. Blocks of equal pairs, all side by
side, replaced chunks of equal rows taken in rounds ("colours") of chunks that could not write
the same particle: the rounds left a thread idle whenever its share of a round's chunks held
fewer pairs (92 % of the even share in the dam break at t = 0.3 s); the rates took 0.91-1.0 x
the time on 2 threads (in-process A/B, median of per-round ratios, four repeats).
"""
from __future__ import annotations

import numba
import numpy as np
from numba import njit, prange

from .cell_list import CellList, offsets, row_range

SKIN = 0.05  # the extra reach, as a fraction of the support radius (see the module docstring)


@njit(cache=True, inline="always")
def _ahead(i, dy, dz, j0):
    """Where the candidates after particle i start in the cell row (dy, dz) around it: the
    particles of the rows ahead in the cell order come after i, those of its own row from i + 1."""
    return i + 1 if dy == 0 and dz == 0 else j0


@njit(cache=True, parallel=True, fastmath=True)
def _fill(x, kind, cells, start, nx, ny, dim, reach, r2, i0, i1, room, scratch, counts, ahead):
    """Rows i0 .. i1 - 1 into the scratch rows: row i is scratch[(i - i0) room:][:counts[i]], its
    neighbours j > i in increasing order. The fill writes every candidate into the next free
    slot and keeps it by moving on or not, without a branch on the distance (about half the
    candidates are rejected, at random); a row holds at most `room` entries, and counts[i] is
    its number of neighbours even where that is more (the caller then fills the rows again with
    more room). ahead[i]: the last j listed minus i (0 for an empty row)."""
    ry, rz = offsets(dim, reach)
    for i in prange(i0, i1):
        fluid_i = kind[i] == 0
        xi0, xi1, xi2 = x[i, 0], x[i, 1], x[i, 2]
        c = cells[i]
        base = (i - i0) * room
        k = 0
        for dz in range(0, rz + 1):
            for dy in range(-ry if dz > 0 else 0, ry + 1):
                j0, j1 = row_range(c, dy, dz, nx, ny, start, reach)
                for j in range(_ahead(i, dy, dz, j0), j1):
                    a = xi0 - x[j, 0]
                    b = xi1 - x[j, 1]
                    e = xi2 - x[j, 2]
                    if k < room:
                        scratch[base + k] = j
                    k += (a * a + b * b + e * e < r2) & (fluid_i | (kind[j] == 0))
        counts[i] = k
        kept = min(k, room)
        ahead[i] = scratch[base + kept - 1] - i if kept > 0 else 0


STEP_MAX = 1 << 16  # a step from one listed neighbour to the next below this takes one uint16 entry


@njit(cache=True, inline="always")
def next_neighbour(nbrs, k, j):
    """Read the entry at k of a row: (k of the next entry, the neighbour), the row's previous
    neighbour being j (the row's own particle i before its first). An entry is the step from
    the previous neighbour (1 .. STEP_MAX - 1), or 0 and then the step's low and high 16 bits."""
    d = np.int64(nbrs[k])
    if d == 0:
        return k + 3, j + (np.int64(nbrs[k + 1]) | (np.int64(nbrs[k + 2]) << 16))
    return k + 1, j + d


@njit(cache=True, parallel=True)
def _encoded_lengths(scratch, room, counts, i0, i1, lens):
    """The entries (uint16) that rows i0 .. i1 - 1 of the scratch rows take in the list, into
    lens[i + 1] (the offsets, before they are summed)."""
    for i in prange(i0, i1):
        base = (i - i0) * room
        last = i
        n = 0
        for k in range(counts[i]):
            j = scratch[base + k]
            n += 1 if j - last < STEP_MAX else 3
            last = j
        lens[i + 1] = n


@njit(cache=True, parallel=True)
def _pack(scratch, room, counts, offs, i0, i1, nbrs):
    """Rows i0 .. i1 - 1 from the scratch rows into the list, each from its offset, as steps."""
    for i in prange(i0, i1):
        base = (i - i0) * room
        o = offs[i]
        last = i
        for k in range(counts[i]):
            j = scratch[base + k]
            d = j - last
            last = j
            if d < STEP_MAX:
                nbrs[o] = d
                o += 1
            else:
                nbrs[o] = 0
                nbrs[o + 1] = d & 0xFFFF
                nbrs[o + 2] = d >> 16
                o += 3


@njit(cache=True, parallel=True)
def _largest_shift2(x, x0):
    m = 0.0
    for i in prange(x.shape[0]):
        a = x[i, 0] - x0[i, 0]
        b = x[i, 1] - x0[i, 1]
        e = x[i, 2] - x0[i, 2]
        m = max(m, a * a + b * b + e * e)
    return m


@njit(cache=True)
def _cut_blocks(counts, ahead, bounds, spill):
    """Block b ends after the first row where the pairs so far reach (b + 1) / nb of all pairs
    (the last block at the last row; fewer blocks where there are fewer rows); spill[b]: how far
    past its end its rows write (VerletList._blocks). Returns the number of blocks."""
    n = counts.shape[0]
    nb = spill.shape[0]
    total = 0
    for i in range(n):
        total += counts[i]
    bounds[0] = 0
    used = 0
    run = 0
    last = -1
    for i in range(n):
        run += counts[i]
        last = max(last, i + ahead[i])
        if i == n - 1 or (used < nb - 1 and run * nb >= (used + 1) * total):
            spill[used] = max(last - i, 0)  # rows i + 1 .. last lie past the block
            used += 1
            bounds[used] = i + 1
            last = -1
    return used


MAX_BYTES_PER_PARTICLE = 400  # a larger list is not kept: the loops use cell rows instead
CHUNK = 1 << 15  # rows filled at a time into the scratch rows, then packed end to end
ROOM = 1.25  # room of a scratch row: this times the longest row so far, plus ROOM_EXTRA
ROOM_EXTRA = 8
GROW = 1.1  # the list's allocation: this times the pairs of the last build (room to grow)


def list_bytes(n: int, dim: int, radius: float, dp: float, skin: float = SKIN) -> float:
    """About how many bytes the list of n particles on a lattice of spacing dp takes at most:
    the pairs ahead of a particle within (1 + skin) radius (half the lattice points of that
    ball or disc; wall-wall pairs, not listed, are not taken off), a uint16 each and two more
    for each of the cell rows ahead (the long steps), GROW times that allocated, and the offsets
    and counts (int64)."""
    r = (1 + skin) * radius / dp
    ball = {1: 2 * r, 2: np.pi * r * r, 3: 4 / 3 * np.pi * r**3}[dim]
    rows_ahead = {1: 1, 2: 2, 3: 5}[dim]
    return n * (GROW * 2 * (0.5 * ball + 2 * rows_ahead) + 16)


def block_count() -> int:
    """How many blocks of rows the list is cut into (VerletList.bounds): 16, or the next multiple
    of 16 at or above the machine's largest thread count, so that every thread has blocks to take.
    It does not depend on the number of threads a run uses, so neither do the sums."""
    return 16 * -(-max(int(numba.config.NUMBA_NUM_THREADS), 1) // 16)


class VerletList:
    """The pair list of one particle set: `build` it from a cell list, ask `holds` before use."""

    def __init__(self, radius: float, skin: float = SKIN):
        self.radius = float(radius)  # the support the list must cover [m]
        self.skin = float(skin)
        self.offs = np.zeros(1, dtype=np.int64)
        self.nbrs = np.zeros(0, dtype=np.uint16)  # the rows end to end, as steps (next_neighbour)
        self.builds = 0
        self.longest = 0  # the longest row of the last build (the scratch rows' room for the next)
        self.overflows = 0  # chunks that found a row longer than their room and filled again
        self._scratch = np.zeros(0, dtype=np.int32)  # CHUNK rows of equal room, filled before packing
        self._built_on = None  # the build positions the list was made from
        self.counts = np.zeros(0, dtype=np.int32)
        self._ahead = np.zeros(0, dtype=np.int32)  # each row's last neighbour - i (the blocks' spills)
        self.bounds = np.zeros(2, dtype=np.int64)
        self.spill = np.zeros(1, dtype=np.int64)

    @property
    def reach(self) -> float:
        """How far the list reaches: (1 + skin) x the support radius [m]."""
        return self.radius * (1.0 + self.skin)

    def build(self, x: np.ndarray, kind: np.ndarray, cl: CellList) -> None:
        """List the pairs closer than `reach` of the positions x (sorted, with cl built on them).
        x is the array of build positions that `holds` is later asked about; the list holds
        for that array only, so particle fields replaced wholesale (a restored checkpoint)
        force a new build.

        The rows are filled CHUNK at a time into scratch rows of equal room (ROOM x the longest
        row so far + ROOM_EXTRA; a chunk with a longer row is filled again with more room), then
        packed end to end: the list holds its pairs and nothing else, and the scratch rows are
        the same few MB at any size."""
        n = x.shape[0]
        cells, start, nx, ny, dim, reach = cl.args
        r2 = self.reach**2
        if self.counts.shape[0] != n:  # the arrays of the last build are reused: no temporaries a particle
            self.counts = np.empty(n, dtype=np.int32)
            self.offs = np.zeros(n + 1, dtype=np.int64)
            self._ahead = np.empty(n, dtype=np.int32)
        counts, offs, ahead = self.counts, self.offs, self._ahead
        self._built_on = None  # the list is being rebuilt: it holds for no positions until done
        room = int(ROOM * max(self.longest, 1)) + ROOM_EXTRA
        i0 = 0
        while i0 < n:
            i1 = min(n, i0 + CHUNK)
            if self._scratch.shape[0] < (i1 - i0) * room:
                self._scratch = np.empty(CHUNK * room, dtype=np.int32)
            _fill(x, kind, cells, start, nx, ny, dim, reach, r2, i0, i1, room, self._scratch, counts, ahead)
            top = int(counts[i0:i1].max())
            if top > room:  # a row longer than its room: this chunk again, with room for it
                self.overflows += 1
                room = int(ROOM * top) + ROOM_EXTRA
                continue
            _encoded_lengths(self._scratch, room, counts, i0, i1, offs)
            rows = offs[i0 + 1: i1 + 1]
            np.cumsum(rows, out=rows)
            rows += offs[i0]
            need = int(offs[i1])
            if self.nbrs.shape[0] < need:  # more pairs than the last build: grow, keeping the rows so far
                more = max(int(GROW * need * n / i1), need) + 1024
                grown = np.empty(more, dtype=np.uint16)
                grown[: offs[i0]] = self.nbrs[: offs[i0]]
                self.nbrs = grown
            _pack(self._scratch, room, counts, offs, i0, i1, self.nbrs)
            i0 = i1
        total = int(offs[-1])
        if self.nbrs.shape[0] > 2 * GROW * total + 1024:  # far fewer pairs than the allocation: give it back
            self.nbrs = self.nbrs[: int(GROW * total) + 1024].copy()
        self.longest = int(counts.max()) if n else 0
        self._blocks(counts, ahead)
        self._built_on = x
        self.builds += 1

    def _blocks(self, counts: np.ndarray, ahead: np.ndarray) -> None:
        """Cut the rows into blocks of consecutive particles holding about the same number of
        pairs (block b: rows bounds[b] .. bounds[b + 1] - 1; at most block_count() blocks, fewer
        where rows are few). A loop that adds each pair to both particles writes, from block b,
        to the block's own particles and to the spill[b] particles after it (its rows reach no
        further ahead), so the blocks can run side by side, each keeping what it adds beyond its
        end apart until all are done. Equal pairs give each thread about the same work."""
        nb = block_count()
        bounds = np.empty(nb + 1, dtype=np.int64)
        spill = np.empty(nb, dtype=np.int64)
        used = _cut_blocks(counts, ahead, bounds, spill)
        self.bounds, self.spill = bounds[: used + 1].copy(), spill[:used].copy()

    def holds(self, x: np.ndarray, x_built: np.ndarray) -> bool:
        """True while no particle has moved more than skin / 2 x the support since the build
        (positions x_built), so that the list still holds every pair within the support."""
        if x_built is not self._built_on or x.shape[0] + 1 != self.offs.shape[0]:
            return False
        limit = 0.5 * self.skin * self.radius
        return _largest_shift2(x, x_built) <= limit * limit

    def pairs(self, i: int) -> np.ndarray:
        """The listed neighbours j > i of particle i (for tests)."""
        out = []
        k, j = int(self.offs[i]), i
        while k < self.offs[i + 1]:
            k, j = next_neighbour(self.nbrs, k, j)
            out.append(j)
        return np.array(out, dtype=np.int64)

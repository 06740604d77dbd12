"""All-pairs neighbour search: O(N^2), the reference the cell list is tested against."""
import numpy as np


def all_pairs(x: np.ndarray, radius: float) -> set[tuple[int, int]]:
    """Every ordered pair (i, j), i != j, with |x_i - x_j| < radius."""
    x = np.asarray(x, dtype=float)
    pairs = set()
    for i in range(x.shape[0]):
        r2 = np.sum((x - x[i]) ** 2, axis=1)
        for j in np.nonzero(r2 < radius * radius)[0]:
            if j != i:
                pairs.add((i, int(j)))
    return pairs

"""Neighbour search: the cell-linked list (production) and all-pairs (reference)."""
from .all_pairs import all_pairs
from .cell_list import CellList, Grid, neighbour_counts, neighbour_lists

__all__ = ["CellList", "Grid", "all_pairs", "neighbour_counts", "neighbour_lists"]

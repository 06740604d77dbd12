"""Output: XDMF/HDF5 or VTU/PVD frames, probes.csv, summary.json, all written atomically; reading runs back."""
from .frames import FRAME_FORMATS
from .run_folder import Run, load_run, write_probes_csv, write_summary
from .vtk import read_pvd, read_vtu, write_pvd, write_vtu
from .xdmf import read_frame, read_index

__all__ = ["FRAME_FORMATS", "Run", "load_run", "read_frame", "read_index", "read_pvd", "read_vtu", "write_probes_csv", "write_pvd", "write_summary", "write_vtu"]

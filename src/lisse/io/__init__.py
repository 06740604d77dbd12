"""Output: VTU/PVD frames, probes.csv, summary.json, all written atomically; reading runs back."""
from .run_folder import Run, load_run, write_probes_csv, write_summary
from .vtk import read_pvd, read_vtu, write_pvd, write_vtu

__all__ = ["Run", "load_run", "read_pvd", "read_vtu", "write_probes_csv", "write_pvd", "write_summary", "write_vtu"]

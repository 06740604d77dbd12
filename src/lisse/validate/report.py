"""The validation report: report.md and report.html with the table, the figures and the machine."""
from __future__ import annotations

import datetime
import html
import os
import platform

import numba
import numpy as np

from .. import __version__
from ..io.atomic import write_text


def machine() -> dict:
    return {"lisse": __version__, "python": platform.python_version(), "numpy": np.__version__,
            "numba": numba.__version__, "platform": platform.platform(), "cpus": os.cpu_count(),
            "threads": numba.get_num_threads(), "date": datetime.date.today().isoformat()}


def _fmt(v) -> str:
    if isinstance(v, (int, np.integer)) or (isinstance(v, float) and v.is_integer() and abs(v) < 1e6):
        return str(int(v))
    return f"{v:.3g}"


def rows(outcomes):
    for o in outcomes:
        for m in o.metrics:
            judged = m.threshold is not None
            yield (o.case, m.name, f"{_fmt(m.value)} {m.unit}".strip(),
                   f"{m.op} {_fmt(m.threshold)} {m.unit}".strip() if judged else "-",
                   ("pass" if m.passed else "FAIL") if judged else "reported", str(o.particles) if o.particles else "-", f"{o.wall_s:.0f} s",
                   o.resolution)


HEADER = ("case", "metric", "value", "threshold", "result", "particles", "wall time", "resolution")


def write_report(out, outcomes, quick: bool) -> None:
    m = machine()
    mode = "quick (reduced resolutions)" if quick else "full resolution"
    n_fail = sum(not mt.passed for o in outcomes for mt in o.metrics)
    verdict = "every metric passed" if n_fail == 0 else f"{n_fail} metric(s) failed"
    md = ["# lisse validation report", "",
          f"`lisse validate{' --quick' if quick else ''}`: {mode}; {verdict}.", "",
          "Machine: " + ", ".join(f"{k} {v}" for k, v in m.items()), "",
          "| " + " | ".join(HEADER) + " |", "|" + "---|" * len(HEADER)]
    md += ["| " + " | ".join(r) + " |" for r in rows(outcomes)]
    for o in outcomes:
        md += ["", f"## {o.case}", "", f"{o.resolution}; {'pass' if o.passed else 'FAIL'}."
               + (f" {o.notes}" if o.notes else ""), ""]
        md += [f"![{o.case}](figures/{f.name})" for f in o.figures]
    write_text(out / "report.md", "\n".join(md) + "\n")
    h = ["<!DOCTYPE html><html><head><meta charset='utf-8'><title>lisse validation report</title>",
         "<style>body{font-family:sans-serif;max-width:1100px;margin:auto}td,th{padding:3px 8px;border-bottom:1px "
         "solid #ddd}.FAIL{color:#b00;font-weight:bold}.pass{color:#070}img{max-width:100%}</style></head><body>",
         "<h1>lisse validation report</h1>", f"<p><code>lisse validate{' --quick' if quick else ''}</code>: "
         f"{html.escape(mode)}; {html.escape(verdict)}.</p>",
         "<p>Machine: " + html.escape(", ".join(f"{k} {v}" for k, v in m.items())) + "</p>",
         "<table><tr>" + "".join(f"<th>{c}</th>" for c in HEADER) + "</tr>"]
    for r in rows(outcomes):
        h.append("<tr>" + "".join(f"<td class='{html.escape(c)}'>{html.escape(c)}</td>" for c in r) + "</tr>")
    h.append("</table>")
    for o in outcomes:
        h.append(f"<h2>{html.escape(o.case)}</h2><p>{html.escape(o.resolution)}; {'pass' if o.passed else 'FAIL'}. "
                 f"{html.escape(o.notes)}</p>")
        h += [f"<img src='figures/{f.name}' alt='{html.escape(o.case)}'>" for f in o.figures]
    h.append("</body></html>")
    write_text(out / "report.html", "\n".join(h) + "\n")

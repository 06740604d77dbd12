"""The built-in cases: TOML files shipped in this folder, one per case (`lisse cases`).

Each file's header says what the case shows; `lisse cases --show NAME` prints it for users to
copy and edit. The same cases written with the Python API are in docs/examples/.
"""
from importlib import resources

from ..case import CaseError, load_case

_FILES = {p.name[: -len(".toml")]: p for p in resources.files(__package__).iterdir() if p.name.endswith(".toml")}
ORDER = ("hydrostatic", "dam-break", "drop-splash")
BUILTIN = {name: _FILES[name] for name in ORDER + tuple(sorted(set(_FILES) - set(ORDER))) if name in _FILES}


def builtin_case(name: str, **overrides):
    """The built-in case `name` with fields replaced by `overrides`."""
    try:
        path = BUILTIN[name]
    except KeyError:
        raise CaseError(f"case: unknown built-in case {name!r}; allowed: {', '.join(BUILTIN)}") from None
    with resources.as_file(path) as f:
        case = load_case(f)
    return case.with_overrides(**overrides) if overrides else case


def description(name: str) -> str:
    return builtin_case(name).description

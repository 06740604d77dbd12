"""The built-in cases, by name: each module gives DESCRIPTION and build() -> Case."""
from ..case import CaseError
from . import dam_break, drop_splash, hydrostatic

BUILTIN = {"hydrostatic": hydrostatic, "dam-break": dam_break, "drop-splash": drop_splash}


def builtin_case(name: str, **overrides):
    """The built-in case `name` with fields replaced by `overrides`."""
    try:
        module = BUILTIN[name]
    except KeyError:
        raise CaseError(f"case: unknown built-in case {name!r}; allowed: {', '.join(BUILTIN)}") from None
    case = module.build()
    return case.with_overrides(**overrides) if overrides else case

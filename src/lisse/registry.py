"""Registries of named plug-ins: a dict from the name a case file gives to the class, filled by
a decorator (`lisse.schemes.SCHEMES`, `lisse.boundaries.BOUNDARIES`)."""
from __future__ import annotations


def registrar(table: dict):
    """A class decorator that adds a class to `table` under its `name` attribute."""

    def register(cls: type) -> type:
        if not getattr(cls, "name", ""):
            raise ValueError(f"{cls.__name__} has no name to register it by")
        table[cls.name] = cls
        return cls

    return register

"""Every method by its name: adding a method is one module with a METHOD and one entry here."""

from __future__ import annotations

from . import bundle, classical, developed, polynomial, rigorous
from .interface import Method

METHODS: dict[str, Method] = {m.name: m for m in (developed.METHOD, classical.METHOD, bundle.METHOD,
                                                  polynomial.METHOD, rigorous.METHOD)}


def method(name: str) -> Method:
    try:
        return METHODS[name]
    except KeyError:
        raise ValueError(f"unknown method {name!r} (expected one of {', '.join(METHODS)})") from None

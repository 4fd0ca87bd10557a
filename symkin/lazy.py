"""Lazy facades: a package's public names, imported on first use (PEP 562).

Each subpackage's ``__init__`` lists its public names and the module that
defines each; nothing is imported until a name is used, so ``import symkin``
loads little beyond SymPy, and a facade never imports the modules below it
at import time (the one-way layers see only the defining modules' imports).

Examples
--------
>>> import types
>>> from symkin.lazy import attach
>>> getattr_, dir_, all_ = attach("symkin.core", {"coordinates": ".coordinates"})
>>> getattr_("coordinates").__module__
'symkin.core.coordinates'
>>> all_
['coordinates']
>>> getattr_("nothing")
Traceback (most recent call last):
...
AttributeError: module 'symkin.core' has no attribute 'nothing'
"""

from __future__ import annotations

import importlib
import sys

__all__ = ["attach"]


def attach(package: str, names: dict, modules: tuple = ()):
    """``(__getattr__, __dir__, __all__)`` for a facade.

    Parameters
    ----------
    package : str
        The facade's ``__name__``.
    names : dict
        Public name -> module defining it, relative to ``package``
        (``".coordinates"``); the attribute of that name is looked up there.
    modules : tuple of str
        Submodules reachable as attributes (``symkin.robots``).

    Returns
    -------
    tuple
        The module-level ``__getattr__`` and ``__dir__``, and ``__all__``
        (the names, sorted).
    """
    names = dict(names)
    modules = tuple(modules)

    def __getattr__(name):
        if name in modules:
            value = importlib.import_module(f".{name}", package)
        elif name in names:
            value = getattr(importlib.import_module(names[name], package), name)
        else:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        setattr(sys.modules[package], name, value)  # later lookups skip this hook
        return value

    def __dir__():
        return sorted(set(names) | set(modules) | set(vars(sys.modules[package])))

    return __getattr__, __dir__, sorted(names)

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
>>> getattr_("coordinates").__name__
'coordinates'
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

__all__ = ["attach", "public", "PUBLIC_MODULE"]

#: The module every public class and function names as its own (NumPy's ``set_module``).
PUBLIC_MODULE = "symkin"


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


def public(*objects):
    """Give each object ``__module__ = "symkin"`` (NumPy's ``set_module``); returns the first.

    Reprs, tracebacks' exception names and pickles then say ``symkin.Jacobian``
    rather than the module that defines it (a pickle loads through
    ``symkin``'s facade, whatever the layout). The defining module stays in
    ``__symkin_path__`` (the doctest collector reads it there).

    Examples
    --------
    >>> class Demo:
    ...     pass
    >>> public(Demo).__module__, Demo.__symkin_path__
    ('symkin', 'symkin.lazy')
    """
    for obj in objects:
        if obj.__module__ == PUBLIC_MODULE and hasattr(obj, "__symkin_path__"):
            continue  # an alias of an object made public already (Link is Step)
        path = obj.__module__
        obj.__module__ = PUBLIC_MODULE
        try:
            obj.__symkin_path__ = path
        except (AttributeError, TypeError):  # a builtin-like object without a __dict__
            pass
    return objects[0] if objects else None

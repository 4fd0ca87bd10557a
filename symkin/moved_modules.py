"""The module paths of symkin 0.1's flat layout, still importable with a ``DeprecationWarning``.

symkin's modules moved into layered subpackages (``symkin.core``,
``symkin.kinematics``, …; the README's "House" table). ``import
symkin.jacobians`` and ``from symkin.program import Program`` keep working
for one release: the old path is a module whose attributes are looked up,
in order, in the modules that hold its names now, and importing it warns
once, naming them. Pickles that name an old path load the same way.

Examples
--------
>>> import sys, warnings
>>> _ = sys.modules.pop("symkin.walk", None)     # (imported once already, it does not warn again)
>>> with warnings.catch_warnings(record=True) as w:
...     warnings.simplefilter("always")
...     from symkin.walk import axis_map
>>> axis_map.__module__, w[0].category.__name__
('symkin.kinematics.program_propagation', 'DeprecationWarning')
>>> str(w[0].message)
'symkin.walk is deprecated and will be removed: use symkin.kinematics.program_propagation'
"""

from __future__ import annotations

import importlib
import importlib.abc
import importlib.machinery
import sys
import types
import warnings

__all__ = ["MOVED", "install"]

#: old module (under ``symkin.``) -> the modules that hold its names now, first the main one.
MOVED = {
    "files": ("output",),
    "cbuild": ("numeric.c_build",),
    "backends": ("numeric.array_backends",),
    "sweep": ("numeric.sweep",),
    "codegen": ("core.code_export",),
    "coords": ("core.coordinates",),
    "simplification": ("core.simplification",),
    "determinants": ("core.determinants",),
    "singular": ("core.singular_sets",),
    "printing": ("core.latex",),
    "result": ("core.results",),
    "program": ("core.program", "model.form", "kinematics.program_builders"),
    "rotation": ("spatial.rotations",),
    "angular": ("spatial.angular_velocity",),
    "joints": ("model.joints",),
    "dh": ("model.dh",),
    "walk": ("kinematics.program_propagation",),
    "propagation": ("kinematics.velocities",),
    "acceleration": ("kinematics.accelerations",),
    "jacobians": ("kinematics.jacobian", "kinematics.singular_chain", "kinematics.tasks"),
    "analytical": ("kinematics.analytical",),
    "hessian": ("kinematics.jacobian_derivatives",),
    "program_dot": ("kinematics.derivative_programs",),
    "inverse": ("kinematics.inverse",),
    "statics": ("kinematics.statics",),
    "families": ("kinematics.redundant_families",),
    "closedloop": ("parallel.mechanism",),
    "legs": ("parallel.serial_legs",),
    "parallel_catalogue": ("parallel.catalogue",),
    "loopdoc": ("report.loop_documents",),
    "texwidth": ("report.tex_width",),
    "layout": ("report.layout",),
    "document": ("report.document",),
    "derive": ("report.lecture_documents",),
    "display": ("report.jupyter",),
    "expressions": ("io.grammar", "io.safe_text"),
    "filetext": ("io.safe_text",),
    "robotfile": ("io.robot_file",),
    "mechanismfile": ("io.mechanism_file",),
    "urdf": ("io.urdf",),
    "random_chains": ("robots.random_chains",),
}


class _OldPath(types.ModuleType):
    """An old module path: its attributes come from the modules that hold them now."""

    def __getattr__(self, name):
        if name.startswith("__"):
            raise AttributeError(name)
        for target in self.__targets__:
            module = importlib.import_module(f"symkin.{target}")
            if hasattr(module, name):
                return getattr(module, name)
        raise AttributeError(f"module {self.__name__!r} has no attribute {name!r} "
                             f"(it moved to symkin.{self.__targets__[0]})")

    def __call__(self, *args, **kwargs):
        """``symkin.hessian`` is a function and was a module: after ``import symkin.hessian`` the package's
        attribute is this module, so calling it calls the function of its name."""
        return self.__getattr__(self.__name__.rpartition(".")[2])(*args, **kwargs)

    def __dir__(self):
        found = set()
        for target in self.__targets__:
            found.update(dir(importlib.import_module(f"symkin.{target}")))
        return sorted(found)


class _Finder(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    def find_spec(self, fullname, path=None, target=None):
        head, _, old = fullname.partition(".")
        if head == "symkin" and old in MOVED:
            return importlib.machinery.ModuleSpec(fullname, self)
        return None

    def create_module(self, spec):
        old = spec.name.partition(".")[2]
        module = _OldPath(spec.name, f"Deprecated path of symkin.{MOVED[old][0]}.")
        module.__targets__ = MOVED[old]
        return module

    def exec_module(self, module):
        warnings.warn(f"{module.__name__} is deprecated and will be removed: use symkin.{module.__targets__[0]}",
                      DeprecationWarning, stacklevel=2)


_FINDER = _Finder()


def install() -> None:
    """Put the finder of the old paths on ``sys.meta_path`` (once; ``import symkin`` does it)."""
    if _FINDER not in sys.meta_path:
        sys.meta_path.append(_FINDER)

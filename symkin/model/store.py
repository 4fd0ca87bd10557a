"""The store of derived results: what a chain model has computed, kept with it and never part of it.

A chain model (:class:`symkin.model.chain_model.ChainModel`) holds constants
only. What is derived from it -- base-frame transforms, link velocities,
Jacobians in each frame and form, inverses -- is kept in one :class:`Store`
per model object, looked up by :func:`store_of`. The store is not a field of
the model: it is not compared, copied or pickled (a pickle of a chain, or of
a result that names its chain, holds the model's fields and nothing derived,
whatever the chain computed before), and it goes away with its model (the
model holds its store in one private slot, so the results in it, which name
the chain, form a cycle the garbage collector frees).

This is Pinocchio's Model / Data split, for symbolic results: the
algorithms in :mod:`symkin.kinematics` are free functions of the model that
read and fill its store.

Examples
--------
>>> from symkin.robots import planar_2r
>>> arm = planar_2r()
>>> store_of(arm).get(("answer",), lambda: 42), store_of(arm).get(("answer",), lambda: 0)
(42, 42)
>>> len(store_of(arm)), store_of(arm) is store_of(arm), store_of(planar_2r()) is store_of(arm)
(1, True, False)
"""

from __future__ import annotations

import threading

__all__ = ["Store", "store_of", "result_key", "SLOT"]


class Store:
    """Derived results of one model, each made once on first request.

    Keys are tuples whose first entry names the quantity (``("jacobian",
    frame, point, link, task, form)``); :func:`result_key` builds them from
    a derivation's arguments.
    """

    __slots__ = ("_results", "_lock")

    def __init__(self):
        self._results = {}
        self._lock = threading.RLock()

    def get(self, key: tuple, make, keep_errors: tuple = ()):
        """The result under ``key``, made by ``make()`` the first time.

        ``keep_errors``: exception types that are kept as the result too (an
        inverse that does not exist), raised again at once on the next call.
        """
        with self._lock:
            if key not in self._results:
                try:
                    self._results[key] = make()
                except keep_errors as exc:
                    self._results[key] = exc
            found = self._results[key]
        if isinstance(found, BaseException):  # a kept error is raised again, whoever asks
            raise found.with_traceback(None)
        return found

    def peek(self, key: tuple):
        """The result under ``key`` if it has been made, else ``None`` (nothing is derived)."""
        return self._results.get(key)

    def __len__(self):
        return len(self._results)

    def __repr__(self):
        return f"<Store of {len(self)} derived results>"


#: The slot of a model's ``__dict__`` that holds its store (left out of its pickles and copies).
SLOT = "_derived_store"
_CREATE = threading.Lock()


def store_of(model) -> Store:
    """The :class:`Store` of ``model`` (created empty on first use, dropped with the model)."""
    found = model.__dict__.get(SLOT)
    if found is None:
        with _CREATE:
            found = model.__dict__.setdefault(SLOT, Store())  # (a frozen dataclass: written past its __setattr__)
    return found


def result_key(what: str, *args) -> tuple:
    """A hashable key for a derivation's arguments: sequences as tuples, matrices as their entries."""
    out = [what]
    for a in args:
        if hasattr(a, "shape") and hasattr(a, "tolist"):  # a SymPy matrix (a point)
            a = ("matrix", tuple(a))
        elif isinstance(a, list):
            a = tuple(a)
        out.append(a)
    return tuple(out)

"""Session set-up for every test pytest collects here: tests/, the doctests of symkin/ and README.md.

Two things live here: the C-backend cache of the session, and the check of the test tiers.

Tiers (markers registered in pyproject.toml):

* ``symbolic`` -- tier 1, symbolic equality with the lecture's printed results;
  every doctest (symkin/ and README.md) counts as symbolic;
* ``numeric`` -- tier 2, finite differences and identities;
* ``peer`` -- tier 3, agreement with Pinocchio, SciPy, sympy.physics.vector;
  always also ``slow``;
* ``slow`` -- left out of the fast tier ``pytest -m "not slow"`` (``make test-fast``):
  pdflatex, notebook kernels, C compilers, subprocesses, long derivations,
  chosen from ``pytest --durations=0``. ``make test`` runs everything.

Each test file under tests/ declares its tier itself, with a module-level
``pytestmark`` (``pytest.mark.numeric``, or ``[pytest.mark.numeric,
pytest.mark.slow]`` for a file that is slow throughout). A single slow test
carries ``@pytest.mark.slow`` next to it, a slow case of a parametrised test
``pytest.param(..., marks=pytest.mark.slow)`` (tests/_slow.py has the slow
arms of the catalogue), and a peer test in a file of another tier
``@pytest.mark.peer`` and ``@pytest.mark.slow``: it is then a peer test only,
not also one of the file's tier.

The hook below marks the doctests (they have no file to mark) and stops the
collection, naming the file, when a test carries no tier.
"""

import doctest

import pytest

TIER_MARKS = ("symbolic", "numeric", "peer")

_from_module = doctest.DocTestFinder._from_module


def _from_symkin_module(self, module, obj):
    """A public class or function says ``__module__ = "symkin"`` (symkin.lazy.public); its doctests belong to
    the module that defines it, which it keeps in ``__symkin_path__`` (never to the facade that re-exports it)."""
    path = getattr(obj, "__dict__", {}).get("__symkin_path__")
    if path is not None and module is not None:
        return path == module.__name__
    return _from_module(self, module, obj)


doctest.DocTestFinder._from_module = _from_symkin_module

#: Files whose doctests are slow (paths relative to the repo root). Doctests
#: cannot carry marks of their own, so they are listed here.
SLOW_DOCTESTS = {
    "README.md",           # one item, and the longest of the symbolic tier (~20 s)
    "symkin/numeric/array_backends.py",  # imports CasADi
    "symkin/numeric/sweep.py",     # imports Dask
}


def _tiers(node):
    return {m.name for m in node.iter_markers() if m.name in TIER_MARKS}


def _peer_tests_leave_the_file_tier(items):
    """A test marked ``peer`` in a symbolic or numeric file is a peer test only.

    Its file's ``pytestmark`` would give it the file's tier as well, so that
    tier moves from the module to the module's other tests.
    """
    by_module = {}
    for item in items:
        module = item.getparent(pytest.Module)
        if module is not None:
            by_module.setdefault(module, []).append(item)
    for module, its in by_module.items():
        above = set(module.listchain())  # the module and its parents: the file's own marks, not the test's
        peers = {id(i) for i in its if any(m.name == "peer" and n not in above for n, m in i.iter_markers_with_node())}
        tier = [m for m in module.own_markers if m.name in ("symbolic", "numeric")]
        if not peers or not tier:
            continue
        module.own_markers[:] = [m for m in module.own_markers if m not in tier]
        for item in its:
            if id(item) not in peers:
                for m in tier:
                    item.add_marker(m.name)


@pytest.hookimpl(tryfirst=True)  # before -m deselects by these markers
def pytest_collection_modifyitems(session, config, items):
    """Mark the doctests ``symbolic`` (and ``slow`` in :data:`SLOW_DOCTESTS`); refuse a test without a tier.

    Before that, a peer test in a file of another tier loses the file's tier
    (:func:`_peer_tests_leave_the_file_tier`). A test file whose tests carry none of symbolic, numeric or peer stops the
    run (pytest exits 4) with the message below, so no test goes untiered.
    """
    _peer_tests_leave_the_file_tier(items)
    untiered = {}
    for item in items:
        path = item.nodeid.split("::")[0]
        if isinstance(item, pytest.DoctestItem):
            item.add_marker(pytest.mark.symbolic)
            if path in SLOW_DOCTESTS:
                item.add_marker(pytest.mark.slow)
        elif not _tiers(item):
            untiered[path] = untiered.get(path, 0) + 1
    if untiered:
        raise pytest.UsageError(
            "\n".join(f"{path}: {n} test(s) with no tier marker" for path, n in sorted(untiered.items()))
            + "\n(every test file declares its tier at the top: pytestmark = pytest.mark.symbolic "
            "(tier 1, the lecture's results), pytest.mark.numeric (tier 2, finite differences, identities) "
            "or [pytest.mark.peer, pytest.mark.slow] (tier 3, Pinocchio/SciPy/...); add pytest.mark.slow "
            "to the file, a test or a pytest.param if it runs pdflatex, a kernel, a compiler or a "
            "subprocess, so that `pytest -m \"not slow\"` stays under a minute; see conftest.py at the repo root)"
        )


@pytest.fixture(scope="session", autouse=True)
def symkin_cache(tmp_path_factory):
    """A fresh C-backend cache for the whole session, never the user's ``~/.cache/symkin``.

    Session-scoped and autouse, so it is in place before any test builds a
    module; it is set in ``os.environ``, so subprocesses (the notebook
    kernels, the CLI) inherit it. symkin creates the directory itself
    (owner-only).
    """
    path = tmp_path_factory.mktemp("symkin-cache") / "c"
    mp = pytest.MonkeyPatch()
    mp.setenv("SYMKIN_CACHE", str(path))
    yield path
    mp.undo()

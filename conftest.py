"""Session set-up for every test pytest collects here: tests/, the doctests of symkin/ and README.md."""

import pytest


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

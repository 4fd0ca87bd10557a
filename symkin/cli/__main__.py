"""``python -m symkin.cli`` runs the ``symkin`` command, as ``python -m symkin`` does."""

import sys

from . import main

sys.exit(main())

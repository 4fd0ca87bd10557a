"""``python -m symkin`` runs the ``symkin`` command."""

import sys

from .cli import main

sys.exit(main())

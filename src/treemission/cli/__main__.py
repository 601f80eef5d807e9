"""``python -m treemission.cli.app.app``."""

import sys

from .app import main

sys.exit(main())

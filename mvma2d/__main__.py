"""``python -m mvma2d``: the same as the ``mvma2d`` command."""

import sys

from mvma2d.cli import main

sys.exit(main())

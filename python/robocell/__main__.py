"""``python -m robocell``: the ``robocell`` command."""

import sys

from robocell.cli import main

sys.exit(main())

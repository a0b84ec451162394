"""python -m shipbs: the command-line interface (see shipbs.cli)."""

import sys

from .cli import main

sys.exit(main())

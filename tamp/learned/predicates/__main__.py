"""``python -m tamp.learned.predicates train-predicates ...`` (see :mod:`tamp.learned.predicates.cli`)."""

import sys

from tamp.learned.predicates.cli import main

sys.exit(main())

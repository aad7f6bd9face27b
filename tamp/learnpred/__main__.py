"""``python -m tamp.learnpred train-predicates ...`` (see :mod:`tamp.learnpred.cli`)."""

import sys

from tamp.learnpred.cli import main

sys.exit(main())

"""``python -m tamp``: the ``tamp`` command."""

from tamp.cli import entry_point

entry_point()

"""The package version, importable without the rest of tamp (setup.cfg reads it)."""

__version__ = "0.1.0"

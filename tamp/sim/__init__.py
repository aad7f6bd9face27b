"""Simulation with PyBullet: scenes as PyBullet worlds, replay, rendering."""

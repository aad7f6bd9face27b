"""Geometric verification: scene, collision, IK and motion for a plan's steps."""

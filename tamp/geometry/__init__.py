"""Geometry: scenes, shapes, kinematics, collision checking and motion planning."""

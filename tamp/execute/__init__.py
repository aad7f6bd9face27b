"""Closed-loop execution in PyBullet physics (the seed's Algorithm 1).

Layers, bottom up:

- :mod:`tamp.execute.interfaces`: a skill's policy π and termination condition f_T as
  objects, the hooks faults plug into, what one skill execution returns;
- :mod:`tamp.execute.physics`: a scene as a dynamic PyBullet world (gravity, masses,
  friction), joint tracking, grasping by finger contact, observation of poses;
- :mod:`tamp.execute.policies`: the planned-motion policies and the hand-written f_T;
- :mod:`tamp.execute.algorithm`: Algorithm 1 (observe, back up, retry, replan), faults and
  results.
"""

"""Learned skills: expert demonstrations from the planner, a differentiable Panda FK, and
per-skill imitation policies and termination classifiers (the seed's (L_P, L_E, π, f_T) with
π and f_T learned). torch and PyBullet load only in the modules that need them."""

"""Learned predicate classifiers on segmented point clouds.

Data (:mod:`.data`), networks (:mod:`.model`), training (:mod:`.train`), the
``train-predicates`` command (:mod:`.cli`) and Observe's ``predicates="learned"`` (:mod:`.perceive`).
"""

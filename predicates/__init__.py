"""The Panda/TableEnv predicate classifiers:

* :mod:`predicates.spatial` -- ``on``, ``ontable``, ``clear``, ``under``
* :mod:`predicates.grasp` -- ``inhand``, ``handempty``
* :mod:`predicates.reach` -- ``inworkspace`` (an approximation; IK is the real test)

They plug into the engine as any package's would: each registers itself with
:data:`tamp.geometry.classifiers.PREDICATES` when its module is imported, and ``setup.cfg``
declares them under the entry-point group ``tamp.predicates``. The body geometry they share
(bounds, horizontal faces) is the engine's :mod:`tamp.geometry.surfaces`.
"""

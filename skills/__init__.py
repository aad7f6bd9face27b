"""The Panda/TableEnv geometric skill implementations: pick, place, stack, unstack
(:mod:`skills.manipulation`), pull and push with the hook (:mod:`skills.hook`).

They plug into the engine as any package's would: each class registers itself with
:data:`tamp.verify.skills.SKILLS` when its module is imported, and ``setup.cfg`` declares
them under the entry-point group ``tamp.skills``, so the engine finds them by name. The
interface they implement is :class:`tamp.verify.skills.SkillImplementation`.
"""

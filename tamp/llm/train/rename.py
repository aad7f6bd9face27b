"""Domains with fresh names: the same structure, predicates, skills, types and objects renamed.

A general adapter trained on a few domains' own names would memorise them; trained also on
renamed copies (``:text`` templates dropped, so words come from the new names), it has to
read whatever names a domain uses. Names are drawn from a word list and from made-up
words, in the styles users write: ``crate``, ``dock-free``, ``zalbo``, ``bin3``, ``shelfb``.
"""

from __future__ import annotations

import random
import re
from pathlib import Path

from tamp.lang import load_domain, load_problem

WORDS = """
apple arch bag bale barrel basket bay beam bell bench bin board bolt book bottle bowl box bridge bucket cabinet
cable can cap card cart case cell chair chest clamp coil cone crane crate cube cup deck desk dial disk dock door
drawer drum easel fan fence flag flask floor frame gate gear glass hall hatch hook jar jug key kettle ladder lamp
lane lever lid lock log mat mug nest net nozzle pad pail pan panel pen pier pillar pipe plank plate plug pod pot
pump rack rail ramp ring rod roll room rope sack shelf shovel sink slab slot spool stand station stool tank tap
tile tin tool tray tube valve vase vat wagon wall wheel wire yard zone berth bunk depot hub lab node pit post
""".split()
VERBS = """
fetch carry lift drop load unload stow pack unpack mount unmount push pull slide turn flip open close fill empty
pour stack unstack move drive fly sail ship send bring take grab release attach detach connect charge clean wash
paint seal scan sort mark tag fold hang heat cool mix serve visit board leave enter exit lock unlock
""".split()
STATES = """
free full empty open closed clean dirty hot cold ready busy idle lit dark sealed wet dry loaded stored held near
inside above beside linked charged painted marked sorted folded
""".split()
_SYLLABLES = "ba be bo bu da di do ka ke ki ko lu ma mi mo na ne no pa pe po ra re ri ro sa se so ta te ti to va ve vo za zi zu".split()
_KEYWORDS = frozenset("and or not imply exists forall when either object define domain problem at".split())
_TEXT = re.compile(r':text\s+"(?:[^"\\]|\\.)*"', re.IGNORECASE)
_COMMENT = re.compile(r";[^\n]*")


def made_up(rng: random.Random) -> str:
    return "".join(rng.choice(_SYLLABLES) for _ in range(rng.randint(2, 3)))


class Namer:
    """Fresh, distinct names in one style per domain."""

    def __init__(self, rng: random.Random):
        self.rng, self.used = rng, set()
        self.joiner = rng.choice(["-", "_", ""])

    def fresh(self, pool: list[str], words: int = 1) -> str:
        for _ in range(100):
            parts = [self.rng.choice(pool) if self.rng.random() < 0.75 else made_up(self.rng) for _ in range(words)]
            name = self.joiner.join(parts) if words > 1 else parts[0]
            if name not in self.used and name not in _KEYWORDS:
                self.used.add(name)
                return name
        name = made_up(self.rng) + str(len(self.used))
        self.used.add(name)
        return name

    def objects(self, names: list[str], kind: str) -> dict[str, str]:
        """Fresh names for the objects of one type: numbered, lettered or words."""
        style = self.rng.choice(["number", "letter", "word"]) if len(names) <= 26 else "number"
        base = kind if self.rng.random() < 0.6 else self.fresh(WORDS)
        out = {}
        for i, n in enumerate(sorted(names)):
            if style == "number":
                name = f"{base}{i + self.rng.choice([0, 1])}"
            elif style == "letter":
                name = f"{base}{'abcdefghijklmnopqrstuvwxyz'[i]}"
            else:
                name = self.fresh(WORDS + STATES)
            while name in self.used or name in _KEYWORDS:
                name += "x"
            self.used.add(name)
            out[n] = name
        return out


def mapping(domain_file: Path, problem_files: list[Path], rng: random.Random) -> dict[str, str]:
    """Old name -> new name for the domain's types, predicates, skills, constants and the problems' objects."""
    domain = load_domain(domain_file)
    namer = Namer(rng)
    out: dict[str, str] = {}
    for t in domain.types:
        if t != "object":
            out[t] = namer.fresh(WORDS)
    for p in domain.predicates.values():
        out.setdefault(p.name, namer.fresh(STATES + WORDS, words=rng.choice([1, 1, 2])))
    for s in domain.skills.values():
        out.setdefault(s.name, namer.fresh(VERBS, words=rng.choice([1, 1, 2])))
    by_type: dict[str, set[str]] = {}
    for path in problem_files:
        for name, kind in load_problem(path, domain).all_objects().items():
            by_type.setdefault(kind, set()).add(name)
    for kind, names in sorted(by_type.items()):
        fresh = namer.objects([n for n in names if n not in out], out.get(kind, "thing"))
        out.update(fresh)
    return out


def rewrite(text: str, names: dict[str, str]) -> str:
    """``text`` without comments and ``:text`` templates, every name in ``names`` replaced."""
    text = _TEXT.sub("", _COMMENT.sub("", text))
    if not names:
        return text
    alternation = "|".join(re.escape(n) for n in sorted(names, key=len, reverse=True))
    pattern = re.compile(rf"(?<![\w\-?:])({alternation})(?![\w\-])", re.IGNORECASE)
    lower = {k.lower(): v for k, v in names.items()}
    return pattern.sub(lambda m: lower[m.group(1).lower()], text)


def renamed_copy(domain_dir: Path, out: Path, seed: int) -> Path:
    """A copy of ``domain_dir`` (``domain.pddl``, ``problems/*.pddl``) under ``out`` with fresh names."""
    domain_dir = Path(domain_dir)
    problems = sorted(domain_dir.glob("problems/*.pddl"))
    names = mapping(domain_dir / "domain.pddl", problems, random.Random(f"{domain_dir.name}:{seed}"))
    (out / "problems").mkdir(parents=True, exist_ok=True)
    (out / "domain.pddl").write_text(rewrite((domain_dir / "domain.pddl").read_text(), names))
    for i, path in enumerate(problems):
        (out / "problems" / f"p{i + 1}.pddl").write_text(rewrite(path.read_text(), names))
    return out


__all__ = ["Namer", "mapping", "renamed_copy", "rewrite"]

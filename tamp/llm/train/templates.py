"""Instruction templates: a domain's goal families, each a PDDL goal over object roles and phrasings.

The file is ``<domain folder>/llm/instructions.json``::

    {"classes": {"primary": ["red", "yellow", "blue"]},
     "families": [
       {"name": "two-named-to-rack", "saycan": "structured language",
        "scenes": ["task3-*"],                    # optional: problem-file stems (fnmatch); default all
        "exclude_scenes": ["task4-*"],            # optional
        "roles": {"x": {"type": "box", "holds": "(on ? table)"},   # one object; ``?`` is the object
                  "y": {"type": "box", "class": "primary"},        # one object of a class
                  "O": {"set": "others", "type": "box"}},          # all boxes not bound to a role
        "goal": "(and (on {x} rack) (on {y} rack) {O:(on ? @)})",
        "phrasings": ["Put the {x} and the {y} box on the rack.", ...],
        "heldout": ["..."]}]}

Roles: an object role binds one object of ``type`` (distinct from the other roles'), which
must satisfy ``holds`` (an atom of the initial state, ``?`` standing for the object and
``{y}`` for another object role's: ``"(on ? {y})"``) and be in ``class``. A set role (``set``: a class name, or ``others``) binds every object of
``type`` in that class (``all``: every one; ``others``: every one not bound to an object role) that
satisfies ``holds``; ``min`` (default 1)
is its least size. In ``goal``, ``{x}`` is an object role's object; ``{S:TEXT}`` repeats
TEXT for each member of set S (``?`` the member, ``@`` the surface it is on initially) and
``{S:pairs:TEXT}`` for each unordered pair (``?1``, ``?2``). Phrasings use ``{x}`` only.
``heldout`` phrasings are never trained on; they give the held-out metrics.

An optional lexicon varies the words: ``"aliases"`` maps an object name to descriptions
(``"red": ["scarlet", "cherry-red"]``) and ``"phrases"`` a literal phrase of the phrasings
to alternatives (``"the rack": ["the ledge"]``); each ``{x}`` and each phrase is replaced
by one with probability ``"alias_rate"`` (default 0.3). ``"heldout_aliases"`` and
``"heldout_phrases"`` are used for held-out instances only, so the metrics also measure
descriptions training never showed (keep an evaluation suite's own words there)::

    "aliases": {"red": ["scarlet"]}, "heldout_aliases": {"red": ["brick-red"]},
    "phrases": {"the rack": ["the ledge"]}, "alias_rate": 0.3
"""

from __future__ import annotations

import dataclasses

import fnmatch
import itertools
import json
import random
import re
from dataclasses import dataclass, field
from pathlib import Path

from tamp.errors import TampError
from tamp.model import Problem

FILE = Path("llm") / "instructions.json"
_FIELD = re.compile(r"\{([A-Za-z_]\w*)(?::(pairs:)?([^{}]*))?\}")


@dataclass(frozen=True)
class Role:
    name: str
    type: str = "object"
    holds: str | None = None  # an initial-state atom with ``?`` for the object
    klass: str | None = None
    set: str | None = None  # a class name or "others" (then a set role)
    min: int = 1


@dataclass
class Family:
    name: str
    saycan: str
    goal: str
    roles: list[Role]
    phrasings: list[str]
    heldout: list[str]
    scenes: list[str] = field(default_factory=list)
    exclude_scenes: list[str] = field(default_factory=list)

    def fits_scene(self, stem: str) -> bool:
        if self.scenes and not any(fnmatch.fnmatch(stem, p) for p in self.scenes):
            return False
        return not any(fnmatch.fnmatch(stem, p) for p in self.exclude_scenes)


@dataclass(frozen=True)
class Lexicon:
    """Alternative words for objects (``aliases``) and literal phrases (``phrases``), split
    into training and held-out lists."""

    aliases: dict[str, list[str]] = field(default_factory=dict)
    phrases: dict[str, list[str]] = field(default_factory=dict)
    heldout_aliases: dict[str, list[str]] = field(default_factory=dict)
    heldout_phrases: dict[str, list[str]] = field(default_factory=dict)
    rate: float = 0.3

    def render(self, text: str, objects: dict[str, str], rng: random.Random, heldout: bool = False) -> str:
        """``text`` with each ``{x}`` its object (or, at ``rate``, one of its aliases) and each
        listed phrase (at ``rate``) one of its alternatives."""
        aliases = self.heldout_aliases if heldout else self.aliases
        phrases = self.heldout_phrases if heldout else self.phrases

        def word(m: re.Match) -> str:
            name = objects[m.group(1)]
            options = aliases.get(name, [])
            return rng.choice(options) if options and rng.random() < self.rate else name

        text = _FIELD.sub(word, text)
        for phrase, options in phrases.items():
            if options and phrase in text and rng.random() < self.rate:
                text = text.replace(phrase, rng.choice(options))
        return text

    def words(self) -> dict[str, list[str]]:
        """Every alias of each object, training and held-out (what an instruction may call it)."""
        names = {**self.aliases, **self.heldout_aliases}
        return {n: [*self.aliases.get(n, []), *self.heldout_aliases.get(n, [])] for n in names}


@dataclass
class Templates:
    families: list[Family]
    classes: dict[str, list[str]]
    source: str
    lexicon: Lexicon = field(default_factory=Lexicon)


@dataclass(frozen=True)
class Instance:
    """One family instantiated in one scene: the instruction and its formal goal."""

    family: str
    saycan: str
    instruction: str
    goal: str  # PDDL goal text
    binding: dict[str, str]
    heldout: bool


def _bad(path: Path, message: str) -> TampError:
    return TampError(f"{path}: {message}")


def load_templates(path: str | Path) -> Templates:
    """The templates of an instruction file (a file, or a domain folder holding ``llm/instructions.json``)."""
    path = Path(path)
    if path.is_dir():
        path = path / FILE
    if not path.is_file():
        raise TampError(f"{path}: no instruction file (write one to train the language model; see tamp/llm/train/templates.py)")
    try:
        data = json.loads(path.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise _bad(path, f"not valid JSON: {exc}") from None
    if not isinstance(data, dict) or not isinstance(data.get("families"), list) or not data["families"]:
        raise _bad(path, 'needs a non-empty "families" list')
    classes = data.get("classes", {})
    if not isinstance(classes, dict) or not all(isinstance(v, list) for v in classes.values()):
        raise _bad(path, '"classes" must map names to lists of object names')
    families = [_family(path, i, f, classes) for i, f in enumerate(data["families"])]
    names = [f.name for f in families]
    if len(set(names)) != len(names):
        raise _bad(path, "family names must be unique")
    return Templates(families, {k: [str(o) for o in v] for k, v in classes.items()}, str(path), _lexicon(path, data))


def _lexicon(path: Path, data: dict) -> Lexicon:
    maps = {}
    for key in ("aliases", "phrases", "heldout_aliases", "heldout_phrases"):
        value = data.get(key, {})
        if not isinstance(value, dict) or not all(isinstance(v, list) and all(isinstance(w, str) for w in v)
                                                  for v in value.values()):  # fmt: skip
            raise _bad(path, f'"{key}" must map names to lists of strings')
        maps[key] = {str(k): list(v) for k, v in value.items()}
    rate = data.get("alias_rate", 0.3)
    if not isinstance(rate, (int, float)) or not 0 <= rate <= 1:
        raise _bad(path, '"alias_rate" must be a number from 0 to 1')
    return Lexicon(**maps, rate=float(rate))


def _family(path: Path, index: int, data, classes: dict) -> Family:
    where = f"family {index + 1}"
    if not isinstance(data, dict):
        raise _bad(path, f"{where} is not an object")
    name = data.get("name")
    if not isinstance(name, str) or not name:
        raise _bad(path, f'{where} needs a "name"')
    where = f"family {name!r}"
    for key in ("goal", "saycan"):
        if not isinstance(data.get(key), str) or not data[key]:
            raise _bad(path, f'{where} needs a "{key}" string')
    phrasings, heldout = data.get("phrasings"), data.get("heldout", [])
    if not isinstance(phrasings, list) or not phrasings or not all(isinstance(p, str) for p in phrasings):
        raise _bad(path, f'{where} needs a non-empty "phrasings" list of strings')
    if not isinstance(heldout, list) or not all(isinstance(p, str) for p in heldout):
        raise _bad(path, f'{where}: "heldout" must be a list of strings')
    roles = []
    for rname, spec in (data.get("roles") or {}).items():
        if not isinstance(spec, dict):
            raise _bad(path, f"{where}: role {rname!r} must be an object")
        role = Role(rname, str(spec.get("type", "object")), spec.get("holds"), spec.get("class"), spec.get("set"),
                    int(spec.get("min", 1)))  # fmt: skip
        for k in (role.klass, role.set):
            if k is not None and k not in ("others", "all") and k not in classes:
                raise _bad(path, f"{where}: role {rname!r} names an unknown class {k!r}")
        roles.append(role)
    known = {r.name for r in roles}
    objects = {r.name for r in roles if r.set is None}
    for r in roles:
        for m in _FIELD.finditer(r.holds or ""):
            if r.set is not None or m.group(1) not in objects or m.group(1) == r.name or m.group(3) is not None:
                raise _bad(path, f"{where}: role {r.name!r}'s holds uses {m.group(0)}, which is not another object role")
    for m in _FIELD.finditer(data["goal"]):
        if m.group(1) not in known:
            raise _bad(path, f"{where}: the goal uses an unknown role {{{m.group(1)}}}")
    for text in phrasings + heldout:
        for m in _FIELD.finditer(text):
            if m.group(1) not in objects or m.group(3) is not None:
                raise _bad(path, f"{where}: phrasing {text!r} uses {m.group(0)}, which is not an object role")
    return Family(name, data["saycan"], data["goal"], roles, list(phrasings), list(heldout),
                  list(data.get("scenes", [])), list(data.get("exclude_scenes", [])))  # fmt: skip


def _holds(problem: Problem, pattern: str, obj: str) -> bool:
    atom = pattern.replace("?", obj).strip("() ").split()
    return any(a.predicate == atom[0] and list(a.args) == atom[1:] for a in problem.init)


def _surface_of(problem: Problem, obj: str) -> str:
    for a in problem.init:
        if a.predicate == "on" and a.args and a.args[0] == obj and len(a.args) == 2:
            return a.args[1]
    raise TampError(f"{obj} is on no surface initially ({{S:... @ ...}} needs one)")


def bindings(family: Family, problem: Problem, classes: dict[str, list[str]]) -> list[dict[str, object]]:
    """Every assignment of the family's roles in ``problem`` (object roles distinct), in a fixed order."""
    singles = [r for r in family.roles if r.set is None]
    choices = []
    for r in singles:
        objs = [o for o in problem.objects_of_type(r.type) if o in problem.objects]
        free = r.holds is None or "{" in r.holds  # a holds naming other roles is checked per binding
        objs = [o for o in objs if (r.klass is None or o in classes[r.klass]) and (free or _holds(problem, r.holds, o))]
        choices.append(objs)
    out = []
    for combo in itertools.product(*choices):
        if len(set(combo)) != len(combo):
            continue
        binding: dict[str, object] = dict(zip((r.name for r in singles), combo))
        # a ``holds`` naming other roles (``(on ? {y})``) is checked once they are bound
        if not all(_holds(problem, _FIELD.sub(lambda m: binding[m.group(1)], r.holds), binding[r.name])
                   for r in singles if r.holds and "{" in r.holds):  # fmt: skip
            continue
        ok = True
        for r in family.roles:
            if r.set is None:
                continue
            objs = [o for o in problem.objects_of_type(r.type) if o in problem.objects]
            if r.set == "others":
                members = [o for o in objs if o not in combo]
            else:
                members = [o for o in objs if r.set == "all" or o in classes[r.set]]
            members = [o for o in members if r.holds is None or _holds(problem, r.holds, o)]
            if len(members) < r.min:
                ok = False
                break
            binding[r.name] = members
        if ok:
            out.append(binding)
    return out


def goal_text(family: Family, problem: Problem, binding: dict[str, object]) -> str:
    def field_(m: re.Match) -> str:
        value = binding[m.group(1)]
        if m.group(3) is None:
            return value if isinstance(value, str) else " ".join(value)
        members = [value] if isinstance(value, str) else list(value)
        if m.group(2):
            return " ".join(m.group(3).replace("?1", a).replace("?2", b) for a, b in itertools.combinations(members, 2))
        text = m.group(3)
        return " ".join((text.replace("@", _surface_of(problem, o)) if "@" in text else text).replace("?", o) for o in members)

    return _FIELD.sub(field_, family.goal)


def instantiate(family: Family, problem: Problem, classes: dict[str, list[str]], rng: random.Random,
                heldout: bool = False, lexicon: Lexicon | None = None) -> Instance | None:  # fmt: skip
    """A random binding and phrasing (a held-out one when ``heldout``; words varied by
    ``lexicon``), or None when none fits."""
    options = bindings(family, problem, classes)
    texts = family.heldout if heldout else family.phrasings
    if not options or not texts:
        return None
    binding = rng.choice(options)
    phrasing = rng.choice(texts)
    objects = {k: v for k, v in binding.items() if isinstance(v, str)}
    instruction = (lexicon or Lexicon(rate=0.0)).render(phrasing, objects, rng, heldout)
    return Instance(family.name, family.saycan, instruction, goal_text(family, problem, binding), objects, heldout)


def rephrase(family: Family, instance: Instance, rng: random.Random, k: int,
             lexicon: Lexicon | None = None) -> list[Instance]:  # fmt: skip
    """Up to ``k`` copies of ``instance`` in other training phrasings of its family (same
    binding, so the same goal; words varied by ``lexicon``): cheap extra goal-set examples
    for an instance already planned. A phrasing is "other" when its plain rendering differs
    from the instance's text, so an instance whose words the lexicon varied may get its own
    phrasing back in other words."""
    plain = lambda t: _FIELD.sub(lambda m: instance.binding[m.group(1)], t)  # noqa: E731
    others = [t for t in family.phrasings if plain(t) != instance.instruction]
    chosen = rng.sample(others, min(k, len(others)))
    lexicon = lexicon or Lexicon(rate=0.0)
    return [dataclasses.replace(instance, instruction=lexicon.render(t, instance.binding, rng)) for t in chosen]


__all__ = ["FILE", "Family", "Instance", "Lexicon", "Role", "Templates", "bindings", "goal_text", "instantiate", "load_templates",
           "rephrase"]

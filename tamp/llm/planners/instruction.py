"""What an instruction says outright: the lexical constraints on goal decoding.

The model decodes goal sets (:mod:`tamp.llm.planners.decoding`); some of what a set must hold
can be read off the instruction's words without it, and then binds the decoder (lexically
constrained decoding, Hokamp & Liu 2017):

- atoms written out, in the domain's syntax (``on(red, rack)``, ``(on red rack)``, ``(not
  (on red rack))``, ``Make false: (on red rack)``) or as a binary predicate
  between two object names (``green on red``), required, or forbidden after a negation;
  an instruction that is written-out atoms and names nothing else is exactly its goal;
- counts on a type ("all five boxes"), a lower bound on the objects of that type a set
  mentions;
- objects listed with "and" ("the red and the blue box"), each of which a set mentions.

Only ground fluents and objects of the task count, so a word that is no object name is
never read as one. Measured on held-out template data and the suites in docs/llm.md (*Atoms
the instruction writes out*, *Infix atoms, counts and lists*).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from tamp.llm.planners.parsing import find_word


@dataclass(frozen=True)
class Constraints:
    """What a decoded goal set must satisfy: hold every ``required`` atom and no ``forbidden``
    one, and mention at least n of the objects of each ``(objects, n)`` in ``at_least``;
    ``exact``: the instruction is those atoms and nothing more (:func:`only_written`)."""

    required: frozenset = frozenset()
    forbidden: frozenset = frozenset()
    at_least: tuple[tuple[frozenset, int], ...] = ()
    exact: bool = False


def read_constraints(instruction: str, problem, facts) -> Constraints:
    """The constraints ``instruction`` puts on a goal set over ``facts`` (the ground task's
    fluents) in ``problem``: :func:`written_atoms`, :func:`counted_objects`, one count of
    one for each of :func:`listed_subjects`, and whether the atoms are all it says."""
    text = written_names(instruction or "", problem.all_objects(), problem.written)
    want, avoid = written_atoms(text, facts)
    listed = tuple((frozenset({o}), 1) for o in sorted(listed_subjects(text, facts)))
    exact = bool(want or avoid) and only_written(text, problem, facts)  # no atom written: no second reading
    return Constraints(want, avoid, counted_objects(text, problem) + listed, exact)


def written_names(instruction: str, objects, written=str) -> str:
    """``instruction`` with each object said in words written as its name: "room b" ->
    ``roomb``, "loc x 1 y 0" -> ``loc-x1-y0`` (:func:`tamp.llm.planners.verbalise.sibling_splits`),
    so the readers below find objects of names an instruction does not spell out. Names
    that read as themselves (``red``, ``rack``) are left alone. Names are split as
    ``written`` spells them (``tankA``: "tank a")."""
    from tamp.llm.planners.verbalise import sibling_splits

    spoken = {words: name for name, words in sibling_splits(objects, written).items() if words != name.lower()}
    if not spoken:
        return instruction
    gap = r"[\s-]+"
    said = [gap.join(map(re.escape, w.split())) for w in sorted(spoken, key=len, reverse=True)]
    pattern = r"(?<![\w-])(" + "|".join(said) + r")(?![\w-])"
    return re.sub(pattern, lambda m: spoken[" ".join(re.split(gap, m.group(1).lower()))], instruction, flags=re.I)


def _subjects(facts) -> set[str]:
    """The objects that are the first argument of some fact."""
    return {f[1] for f in facts if len(f) > 1}


def _any_of(words) -> str:
    """A regex alternation of ``words``, longest first (so "b10" is not read as "b1")."""
    return "|".join(map(re.escape, sorted(words, key=len, reverse=True)))


def named_subjects(instruction: str, facts) -> frozenset[str]:
    """The objects ``instruction`` names (as a whole word, any case) that are the first
    argument of some fact: the things a goal can be about (boxes, the hook), not the places
    named only as where they go (the rack, the table)."""
    return frozenset(o for o in _subjects(facts) if find_word(instruction, o))


_WRITTEN = re.compile(r"(?<![\w-])(not\s+|¬\s*)?([A-Za-z_][\w-]*)\s*\(\s*([^()]*?)\s*\)", re.I)
# Where a clause starts (a negation is looked for back to here) and the words that negate
# it: "never put cyan on the rack" asks against on(cyan, rack).
_CLAUSE = re.compile(r"[.,;:!?]|\b(?:and|but|then|or)\b", re.I)
_NEGATION = re.compile(r"\b(?:not|never|no|without)\b|n't\b|\bdont\b", re.I)


def _negated(text: str, start: int) -> bool:
    """Whether a negation word comes before ``start`` in its clause of ``text``."""
    before = text[:start]
    starts = [c.end() for c in _CLAUSE.finditer(before)]
    return bool(_NEGATION.search(before[starts[-1] if starts else 0:]))


def written_atoms(instruction: str, facts) -> tuple[frozenset, frozenset]:
    """The atoms ``instruction`` writes out, as (asked for, asked against): in the domain's own
    syntax (``on(red, rack)``, ``inhand(blue)``, ``(on red rack)``, the bare atom of a
    predicate whose name joins words, ``loco_free``; :func:`formal_atoms`), or a binary
    predicate written as the word between two object names (``green on red``; a chain ``cyan on yellow on blue``
    writes both atoms; ``the`` may come before the second name; a negation word earlier in
    its clause asks against it). Only atoms of ``facts`` (the ground task's fluents) count;
    ``on(b, rack)`` with ``b`` a variable, an unknown predicate or object, and every word
    that is not such a call or infix are ignored ("the red box on the rack" names no atom:
    ``box`` is no object)."""
    known = _known(facts)
    text = instruction or ""
    want, avoid = set(), set()
    for written in formal_atoms(text, known):
        (avoid if written.negated else want).add(written.atom)
    for negated, atom in _infix_atoms(text, known):
        (avoid if negated else want).add(atom)
    return frozenset(want), frozenset(avoid - want)


def _known(facts) -> dict:
    """Each fact by its lower-case key: instructions are read in any case."""
    return {(f[0].lower(), *(a.lower() for a in f[1:])): f for f in facts}


@dataclass(frozen=True)
class Written:
    """An atom written out in formal syntax: where (``start``, ``end``), and whether it is
    asked against."""

    start: int
    end: int
    negated: bool
    atom: tuple


_PDDL_NOT = re.compile(r"\(\s*not\s*(\([^()]*\))\s*\)", re.I)
_PDDL_ATOM = re.compile(r"\(\s*([A-Za-z_][\w-]*)((?:\s+[\w-]+)*)\s*\)")
# "Make false: (on a b)", "(on a b) false", "not (on a b)": asked against
_SENTENCE = re.compile(r"[.;!?\n]")
_FALSE_BEFORE = re.compile(r"\b(?:false|untrue)\b|(?:\bnot|\bnever|\bno|¬)\s*[:=-]?\s*$", re.I)
_FALSE_AFTER = re.compile(r"\s*(?:(?:is|are|should|must|to|be|become|made)\s+)*(?:false|untrue)\b", re.I)


def formal_atoms(text: str, known: dict) -> list[Written]:
    """The atoms of ``known`` (lower-case key -> fact) that ``text`` writes in formal syntax,
    in order: calls (``on(red, rack)``, ``not on(red, rack)``), PDDL (``(on red rack)``,
    ``(not (on red rack))``) and, bare, the atoms of predicates whose names join words
    (``loco_free``, ``wagon_at flat_car grain_silo``). An atom is asked against when negated
    in its syntax, when "false" comes before it in its sentence, when a negation word comes
    just before it, or when "(is) false" follows it."""
    found: list[tuple[int, int, bool, tuple]] = []
    for m in _WRITTEN.finditer(text):
        args = tuple(a.strip().lower() for a in m.group(3).split(",")) if m.group(3).strip() else ()
        if (atom := known.get((m.group(2).lower(), *args))) is not None:
            found.append((m.start(), m.end(), bool(m.group(1)), atom))
    for m in _PDDL_ATOM.finditer(text):
        atom = known.get((m.group(1).lower(), *m.group(2).lower().split()))
        if atom is not None and not any(s <= m.start() < e for s, e, _, _ in found):
            inside = next((n for n in _PDDL_NOT.finditer(text) if n.start(1) == m.start()), None)
            span = (inside.start(), inside.end()) if inside else (m.start(), m.end())
            found.append((*span, inside is not None, atom))
    for key, atom in known.items():  # bare: "loco_free", "wagon_at flat_car grain_silo"
        if re.search(r"[_-]", key[0]):
            bare = r"\s+".join(re.escape(k) for k in key)
            for m in re.finditer(rf"(?<![\w(-]){bare}(?![\w-])", text, re.I):
                if not any(s <= m.start() < e for s, e, _, _ in found):
                    found.append((m.start(), m.end(), False, atom))
    found.sort(key=lambda f: f[0])
    out, since = [], 0
    for i, (start, end, negated, atom) in enumerate(found):
        since = max([since, *(m.end() for m in _SENTENCE.finditer(text, since, start))])
        after = _FALSE_AFTER.match(text, end, found[i + 1][0] if i + 1 < len(found) else len(text))
        negated = negated or bool(after or _FALSE_BEFORE.search(text, since, start))
        out.append(Written(start, end, negated, atom))
        since = after.end() if after else end  # "(a) false, (b)": the "false" is a's
    return out


def only_written(instruction: str, problem, facts) -> bool:
    """Whether ``instruction`` is formal atoms and nothing else about the task: it writes at
    least one (:func:`formal_atoms`) and, around them, names no object ("(on a b), (clear c) -
    make these hold"; not "(on a b), then put c away"). Such an instruction is its goal."""
    text = instruction or ""
    written = formal_atoms(text, _known(facts))
    if not written:
        return False
    rest, last = [], 0
    for w in written:
        rest.append(text[last:w.start])
        last = w.end
    rest = " ".join([*rest, text[last:]])
    return not any(find_word(rest, o) for o in problem.all_objects())


def _infix_atoms(text: str, known: dict):
    """(negated, atom) for each ``<object> <predicate> [the] <object>`` in ``text`` whose
    atom is in ``known`` (lower-case key -> fact); the second name is matched by lookahead
    so that a chain yields every link."""
    objects = {a for k in known for a in k[1:]}
    binary = {k[0] for k in known if len(k) == 3 and k[0].isalpha()}
    if not objects or not binary:
        return
    names = _any_of(objects)
    pattern = rf"(?<![\w-])({names})\s+({_any_of(binary)})\s+(?:the\s+)?(?=({names})(?![\w-]))"
    for m in re.finditer(pattern, text, re.I):
        atom = known.get((m.group(2).lower(), m.group(1).lower(), m.group(3).lower()))
        if atom is not None:
            yield _negated(text, m.start()), atom


_NUMBERS = {"two": 2, "both": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8, "nine": 9,
            "ten": 10}  # fmt: skip
# A count may not follow "of the" (a partitive: "one of the three boxes"; "a set of three
# boxes" is a count) nor come before a verb of description (the scene, not a request:
# "both boxes are too far to grab").
_PARTITIVE = re.compile(r"\bof\s+the\s+$", re.I)
_DESCRIPTION = re.compile(r"^\s+(?:are|is|were|was|stand|sit|lie)\b", re.I)


def counted_objects(instruction: str, problem) -> tuple[tuple[frozenset, int], ...]:
    """(objects, n) for each count the instruction puts on a type of ``problem`` ("all five
    boxes", "the other four blocks", "a four-block tower", "both boxes"): a goal set for it
    mentions at least n objects of that type (a lower bound: "the other four blocks on the
    blue one" mentions five). Counts above the type's objects, in a negated clause, after
    "of the" or before "are"/"is" are ignored."""
    text = instruction or ""
    types = [t for t in problem.domain.types if t != "object" and t.isalpha()]
    if not types:
        return ()
    pattern = rf"(?<![\w-])({_any_of(_NUMBERS)}|\d+)[\s-]+({_any_of(types)})(?:es|s)?(?![\w-])"
    out: dict[frozenset, int] = {}
    for m in re.finditer(pattern, text, re.I):
        word = m.group(1).lower()
        n = _NUMBERS.get(word) or int(word)
        objects = frozenset(problem.objects_of_type(m.group(2).lower()))
        if (n < 2 or n > len(objects) or _PARTITIVE.search(text[: m.start()]) or _DESCRIPTION.match(text[m.end():])
                or _negated(text, m.start())):  # fmt: skip
            continue
        out[objects] = max(n, out.get(objects, 0))
    return tuple(out.items())


def listed_subjects(instruction: str, facts) -> frozenset[str]:
    """The objects ``instruction`` lists with "and" ("the red, green and blue boxes", "the
    yellow and the blue box", "b6 and b5"), among those that are some fact's first argument
    (:func:`named_subjects`), outside negated clauses: the things the goal is about (on the
    held-out template data every listed object is in the gold set), so a set mentions each."""
    subjects = _subjects(facts)
    if not subjects:
        return frozenset()
    text = instruction or ""
    name = rf"(?<![\w-])(?:{_any_of(subjects)})(?![\w-])"
    item = rf"(?:the\s+)?{name}"
    out = set()
    for m in re.finditer(rf"{item}(?:\s*,\s*{item})*\s*,?\s+and\s+{item}", text, re.I):
        if not _negated(text, m.start()):
            out |= {w.lower() for w in re.findall(name, m.group(0), re.I)}
    lower = {s.lower(): s for s in subjects}
    return frozenset(lower[w] for w in out)


def mentions_enough(atoms, at_least) -> bool:
    """Whether ``atoms`` mention at least n of the objects of each ``(objects, n)``."""
    from tamp.llm.planners.parsing import arguments

    mentioned = {o for a in atoms for o in arguments(a)}
    return all(len(objects & mentioned) >= n for objects, n in at_least)

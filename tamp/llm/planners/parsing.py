"""Robust parsing of language-model output into domain skills and goal atoms.

An LLM's answer is untrusted text. Everything here returns values or records a
:class:`Rejection` with a reason; nothing raises on any input string.

Accepted surface forms for a skill (case-insensitive, any whitespace):

- the skill's ``:text`` template, e.g. ``pick({?a})`` gives ``pick(red)`` and a template
  ``"pick up {?a} from the table"`` gives ``pick up red from the table``;
- the functional form ``name(arg, arg)``;
- the PDDL form ``(name arg arg)``.

A list may be written as a Python list (``["pick(red)", "place(red, rack)"]``), possibly
inside other prose, or as one call per line / separated by commas or semicolons. Goal sets
are a list of lists of atoms, ``[["on(red, rack)", "on(blue, rack)"], [...]]``; a flat list
is one set.
"""

from __future__ import annotations

import ast
import re
from dataclasses import dataclass, field

from tamp.model import Problem
from tamp.plan import Step

DONE = "done"  # the pseudo-skill that ends SayCan's / Text2Motion's loop
MAX_TEXT = 20000  # longer LLM output is cut before parsing (bounded work)
MAX_ITEMS = 64

GroundAtom = tuple[str, ...]  # (predicate, arg, ...)
# A negative goal literal is (NOT, predicate, arg, ...): "not" is reserved in PDDL, so no
# predicate of a domain can be called that.
NOT = "not"


_NEGATED = re.compile(r"\(\s*not\s+(\(.*\))\s*\)|not\s+(\S.*)", re.I)


def negative(atom: GroundAtom) -> GroundAtom:
    """The literal that asks ``atom`` to be false."""
    return (NOT, *atom)


def is_negative(literal: GroundAtom) -> bool:
    return bool(literal) and literal[0] == NOT


def positive(literal: GroundAtom) -> GroundAtom:
    """The atom of a literal: ``literal`` itself, or what a negative one asks to be false."""
    return tuple(literal[1:]) if is_negative(literal) else tuple(literal)


def arguments(literal: GroundAtom) -> tuple[str, ...]:
    """The objects a literal mentions."""
    return positive(literal)[1:]


def split_literals(literals) -> tuple[list[GroundAtom], list[GroundAtom]]:
    """(the atoms ``literals`` ask to hold, the atoms they ask to be false), in their order."""
    return [a for a in literals if not is_negative(a)], [positive(a) for a in literals if is_negative(a)]


def pddl_literal(literal: GroundAtom) -> str:
    """``(on red rack)``, or ``(not (on red rack))`` for a negative literal."""
    if is_negative(literal):
        return "(not " + pddl_literal(positive(literal)) + ")"
    return "(" + " ".join(literal) + ")"


@dataclass(frozen=True)
class Rejection:
    """A proposal that could not be used and why (``kind`` is a short machine-readable tag)."""

    text: str
    kind: str  # malformed | unknown-skill | unknown-object | wrong-arity | wrong-type | precondition | unknown-predicate | duplicate
    reason: str

    def to_dict(self) -> dict:
        return {"text": self.text[:200], "kind": self.kind, "reason": self.reason}


@dataclass
class Parsed:
    """Steps (or atoms) that parsed and the rejected pieces."""

    items: list = field(default_factory=list)
    rejections: list[Rejection] = field(default_factory=list)


_NAME = r"[A-Za-z_][\w\-]*"
_CALL = re.compile(rf"({_NAME})\s*\(([^()\[\]]*)\)")
_SEXPR = re.compile(rf"\(\s*({_NAME})((?:\s+[\w\-]+)*)\s*\)")
_ANY_CALL = re.compile(rf"{_NAME}\s*\([^()\[\]]*\)|\(\s*{_NAME}(?:\s+[\w\-]+)*\s*\)")
_PLACEHOLDER = re.compile(r"\{\s*(\?[^{}\s]+)\s*\}")


def find_word(text: str, word: str) -> re.Match | None:
    """The first place ``text`` names ``word`` as a whole word, in any case; a hyphen joins
    words, so "ice-blue" does not name "blue"."""
    return re.search(rf"(?<![\w-]){re.escape(word)}(?![\w-])", text, re.I)


def _clean(text) -> str:
    if not isinstance(text, str):
        text = "" if text is None else str(text)
    return text[:MAX_TEXT]


def _norm(text: str) -> str:
    return " ".join(text.strip().strip("'\"`").split()).lower()


# -- lists ---------------------------------------------------------------------------------


def _first_bracketed(text: str) -> str | None:
    """The first balanced ``[...]`` region of ``text`` (nested brackets allowed), or None."""
    start = text.find("[")
    while start != -1:
        depth = 0
        for i in range(start, len(text)):
            c = text[i]
            if c == "[":
                depth += 1
            elif c == "]":
                depth -= 1
                if depth == 0:
                    return text[start : i + 1]
        # unbalanced: close it ourselves (generation cut at max_tokens)
        return text[start:] + "]" * depth
    return None


def _literal(region: str):
    try:
        return ast.literal_eval(region)
    except (ValueError, SyntaxError, TypeError, MemoryError, RecursionError):
        return None


def split_items(text) -> list[str]:
    """The strings of the first Python-list-like answer in ``text`` (see module docstring)."""
    text = _clean(text)
    region = _first_bracketed(text)
    if region is not None:
        value = _literal(region)
        if isinstance(value, (list, tuple)):
            flat = [v for v in value if isinstance(v, str)]
            if flat:
                return flat[:MAX_ITEMS]
        # unquoted or broken list: fall back to the calls inside the brackets
        inner = region[1:-1]
        calls = [m.group(0) for m in _ANY_CALL.finditer(inner)]
        if calls:
            return calls[:MAX_ITEMS]
        parts = [p.strip().strip("'\"") for p in re.split(r"[,;\n]", inner)]
        return [p for p in parts if p][:MAX_ITEMS]
    items: list[str] = []
    for line in text.splitlines():
        line = re.sub(r"^\s*(?:[-*]|\d+[.):])\s*", "", line)  # bullets and numbering
        if not line.strip():
            continue
        calls = [m.group(0) for m in _ANY_CALL.finditer(line)]
        items.extend(calls if calls else [line.strip()])
    return items[:MAX_ITEMS]


def split_sets(text) -> list[list[str]]:
    """Goal sets: a list of lists of atom strings; a flat list is one set."""
    text = _clean(text)
    region = _first_bracketed(text)
    if region is None:
        items = split_items(text)
        return [items] if items else []
    value = _literal(region)
    if isinstance(value, (list, tuple)):
        if value and all(isinstance(v, (list, tuple, set)) for v in value):
            return [[a for a in v if isinstance(a, str)] for v in value][:MAX_ITEMS]
        flat = [v for v in value if isinstance(v, str)]
        if flat:
            return [flat]
    # broken nesting: every inner [...] is a set
    inner = region[1:-1]
    sets = [split_items(m.group(0)) for m in re.finditer(r"\[[^\[\]]*\]", inner)]
    sets = [s for s in sets if s]
    if sets:
        return sets[:MAX_ITEMS]
    items = split_items(region)
    return [items] if items else []


# -- skills ------------------------------------------------------------------------------


class Vocabulary:
    """Skill and predicate surface syntax of a problem: templates, names, objects and types."""

    def __init__(self, problem: Problem):
        self.problem = problem
        self.domain = problem.domain
        self.objects = {o.lower(): t for o, t in problem.all_objects().items()}
        self.skills = {name.lower(): s for name, s in self.domain.skills.items()}
        self.predicates = {name.lower(): p for name, p in self.domain.predicates.items()}
        self._skill_templates = [(s, self._template_regex(s.text, s.parameters)) for s in self.skills.values() if s.text]
        self._pred_templates = [(p, self._template_regex(p.text, p.parameters)) for p in self.predicates.values() if p.text]

    @staticmethod
    def _template_regex(text: str, parameters) -> tuple[re.Pattern, list[int]] | None:
        """A regex for a ``{?x}`` template and the parameter index of each group."""
        names = [p.name.lower() for p in parameters]
        pattern, order, pos = "", [], 0
        for m in _PLACEHOLDER.finditer(text):
            pattern += _literal_pattern(text[pos : m.start()])
            name = m.group(1).lower()
            if name not in names:
                return None
            pattern += r"([\w\-]+)"
            order.append(names.index(name))
            pos = m.end()
        pattern += _literal_pattern(text[pos:])
        try:
            return re.compile(pattern, re.IGNORECASE), order
        except re.error:
            return None

    def surface(self, skill: str, args: tuple[str, ...]) -> str:
        """How a ground skill is written in prompts: its template, else ``name(a, b)``."""
        if skill == DONE:
            return "done()"
        s = self.skills.get(skill.lower())
        written = self.problem.written
        if s is not None and s.text and "{" in s.text:
            return s.describe(tuple(map(written, args)))
        return f"{written(skill)}({', '.join(map(written, args))})"

    def atom_surface(self, atom: GroundAtom) -> str:
        """Atoms are always written functionally in prompts: ``on(red, rack)``; a negative
        literal as ``not on(red, rack)``. Names are spelled as the files wrote them
        (``inTank(triXRoll, tankA)``): parsing reads them in any case."""
        if is_negative(atom):
            return "not " + self.atom_surface(positive(atom))
        written = self.problem.written
        return f"{written(atom[0])}({', '.join(map(written, atom[1:]))})"

    def _split(self, text: str, templates, names) -> tuple[str, list[str]] | None:
        """(name, args) of ``text`` by a template, the functional or the PDDL form."""
        t = " ".join(text.split())
        for decl, compiled in templates:
            if compiled is None:
                continue
            regex, order = compiled
            m = regex.fullmatch(t)
            if m and len(order) == decl.arity:
                args = [""] * decl.arity
                for group, index in enumerate(order):
                    args[index] = m.group(group + 1)
                return decl.name, args
        m = re.fullmatch(rf"({_NAME})\s*\(([^()]*)\)", t)
        if m:
            inner = m.group(2).strip()
            args = [a.strip().strip("'\"") for a in re.split(r"[,\s]+", inner)] if inner else []
            return m.group(1), [a for a in args if a]
        m = re.fullmatch(rf"\(\s*({_NAME})((?:\s+[^\s()]+)*)\s*\)", t)
        if m:
            return m.group(1), m.group(2).split()
        m = re.fullmatch(_NAME, t)
        if m and t.lower() in names:  # a bare name: a skill or predicate without arguments
            return t, []
        return None

    def _check_args(self, text: str, name: str, params, args: list[str], what: str) -> Rejection | tuple[str, ...]:
        if len(args) != len(params):
            return Rejection(text, "wrong-arity", f"{what} {name} takes {len(params)} argument(s), got {len(args)}")
        out = []
        for param, arg in zip(params, args):
            a = arg.lower()
            if a not in self.objects:
                return Rejection(text, "unknown-object", f"unknown object {arg!r} (objects: {', '.join(self.objects)})")
            if not self.domain.is_subtype(self.objects[a], param.type):
                return Rejection(text, "wrong-type", f"{arg} is a {self.objects[a]}, {what} {name} needs a {param.type} for {param.name}")
            out.append(a)
        return tuple(out)

    def parse_skill(self, text, allow_done: bool = True) -> Step | Rejection:
        """A :class:`Step` (``Step("done")`` for the stop skill) or a :class:`Rejection`."""
        raw = _clean(text)
        if allow_done and re.fullmatch(r"(done|stop)\s*(\(\s*\))?\.?", _norm(raw)):
            return Step(DONE)
        parsed = self._parse_call(raw, self._skill_templates, self.skills, "skill", "empty proposal",
                                  "a skill call such as pick(red)")  # fmt: skip
        return parsed if isinstance(parsed, Rejection) else Step(*parsed)

    def parse_atom(self, text) -> GroundAtom | Rejection:
        """An atom, or a negative literal written ``not on(red, rack)`` / ``(not (on red rack))``."""
        cleaned = _clean(text)
        parsed = self._parse_call(cleaned, self._pred_templates, self.predicates, "predicate", "empty atom",
                                  "an atom such as on(red, rack)")  # fmt: skip
        m = _NEGATED.fullmatch(_norm(cleaned)) if isinstance(parsed, Rejection) else None
        if m is not None:  # a template may itself start with "not": the plain reading comes first
            inner = self.parse_atom(m.group(1) or m.group(2))
            return inner if isinstance(inner, Rejection) else negative(inner)
        return parsed if isinstance(parsed, Rejection) else (parsed[0], *parsed[1])

    def _parse_call(self, raw: str, templates, decls: dict, what: str, empty: str, example: str):
        """(declared name, checked args) of a skill call or atom, or a :class:`Rejection`."""
        t = _norm(raw)
        if not t:
            return Rejection(raw, "malformed", empty)
        split = self._split(t, templates, decls)
        if split is None:
            return Rejection(raw, "malformed", f"not {example}")
        name, args = split
        decl = decls.get(name.lower())
        if decl is None:
            return Rejection(raw, f"unknown-{what}", f"unknown {what} {name!r} ({what}s: {', '.join(decls)})")
        checked = self._check_args(raw, decl.name, decl.parameters, args, what)
        return checked if isinstance(checked, Rejection) else (decl.name, checked)

    # -- lists --------------------------------------------------------------------------
    def parse_skill_list(self, text, allow_done: bool = True) -> Parsed:
        out = Parsed()
        for item in split_items(text):
            r = self.parse_skill(item, allow_done)
            (out.rejections if isinstance(r, Rejection) else out.items).append(r)
        if not out.items and not out.rejections:
            out.rejections.append(Rejection(_clean(text), "malformed", "no list of skills found"))
        return out

    def parse_goal_sets(self, text) -> Parsed:
        """Goal sets as frozensets of ground atoms; a set with any bad atom is dropped whole."""
        out = Parsed()
        seen: set[frozenset] = set()
        for items in split_sets(text):
            atoms, bad = [], []
            for item in items:
                r = self.parse_atom(item)
                (bad if isinstance(r, Rejection) else atoms).append(r)
            out.rejections.extend(bad)
            if atoms and not bad:
                key = frozenset(atoms)
                if key not in seen:
                    seen.add(key)
                    out.items.append(key)
        if not out.items and not out.rejections:
            out.rejections.append(Rejection(_clean(text), "malformed", "no goal predicate set found"))
        return out


def _literal_pattern(text: str) -> str:
    """A template's literal text as a regex: whitespace flexible, optional around punctuation."""
    out = []
    for token in re.findall(r"\s+|[(),;:\[\]]|[^\s(),;:\[\]]+", text):
        if token.isspace():
            out.append(" ")
        elif len(token) == 1 and token in "(),;:[]":
            out.append("P" + token)
        else:
            out.append("W" + token)
    parts = []
    for i, token in enumerate(out):
        if token == " ":
            near_punct = (i > 0 and out[i - 1][0] == "P") or (i + 1 < len(out) and out[i + 1][0] == "P")
            parts.append(r"\s*" if near_punct else r"\s+")
        elif token[0] == "P":
            parts.append(r"\s*" + re.escape(token[1:]) + r"\s*")
        else:
            parts.append(re.escape(token[1:]))
    return "".join(parts)

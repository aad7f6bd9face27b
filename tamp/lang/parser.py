"""Parse PDDL text into :class:`Domain` and :class:`Problem` objects (lark, LALR).

Every failure, syntactic or semantic, surfaces as :class:`~tamp.errors.TampError`
with file, line and column.

A problem's ``(:scene ...)`` section is parsed as plain s-expressions by the grammar and
read into a :class:`~tamp.geometry.scene_spec.SceneSpec` by :class:`_SceneReader` below;
the syntax is documented there.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable, Union

import lark
from lark import Lark, Token, Transformer, v_args
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken, VisitError

from tamp.errors import SourcePos, TampError
from tamp.model import (
    And,
    AndEffect,
    Atom,
    Domain,
    Equals,
    Exists,
    Forall,
    ForallEffect,
    Imply,
    Literal,
    Not,
    Or,
    Parameter,
    Predicate,
    Problem,
    Skill,
    When,
)
from tamp.model.domain import SUPPORTED_REQUIREMENTS

if TYPE_CHECKING:
    # Imported where scenes are read instead: symbolic problems never load the geometry model.
    from tamp.geometry.scene_spec import BodySpec, PartSpec, PrimitiveSpec, RobotSpec, SceneSpec, ShapeSpec, Value

GRAMMAR = Path(__file__).with_name("pddl.lark")

# How the parser's terminals read in an error message.
_TERMINAL_NAMES = {
    "NAME": "a name",
    "VARIABLE": "a variable",
    "REQUIREMENT": "a requirement",
    "STRING": "a string",
    "NUMBER": "a number",
    "FIELD": "a field such as :pose",
    "DASH": "'-'",
    "SKILL_KEYWORD": "':action'",
    "$END": "end of file",
    "<END-OF-FILE>": "end of file",
}


@cache
def _parser() -> Lark:
    return Lark(
        GRAMMAR.read_text(),
        parser="lalr",
        start=["start", "gd", "effect", "scene"],
        propagate_positions=True,
        maybe_placeholders=False,
        cache=True,  # a pickled parser in the temp folder: ~5 ms to load instead of ~50 ms to build
    )


# ---------------------------------------------------------------------- entry points


def parse_domain(text: str, file: str | None = None) -> Domain:
    """Parse a domain file's text (no semantic checks; see :func:`tamp.lang.loader.load_domain`)."""
    result = _parse(text, file, "start")
    if not isinstance(result, Domain):
        raise TampError("expected a domain, found a problem", result.positions.get("define"), file=file, source=text)
    return result


def parse_problem(text: str, domain: Domain, file: str | None = None) -> Problem:
    """Parse a problem file's text against ``domain`` (no semantic checks)."""
    result = _parse(text, file, "start")
    if not isinstance(result, Problem):
        raise TampError("expected a problem, found a domain", result.positions.get("define"), file=file, source=text)
    result.domain = domain
    return result


def parse_formula(text: str) -> Any:
    """Parse one goal description, e.g. ``"(and (on ?x ?y) (not (clear ?y)))"``."""
    return _parse(text, None, "gd")


def parse_effect(text: str) -> Any:
    """Parse one effect, e.g. ``"(and (holding ?x) (not (handempty)))"``."""
    result = _parse(text, None, "effect")
    return Literal(result, False, result.pos) if isinstance(result, Atom) else result


def parse_scene(text: str, file: str | None = None) -> SceneSpec:
    """Parse a scene file's text: one ``(:scene ...)`` form (see :class:`_SceneReader`)."""
    section = _parse(text, file, "scene")
    spec: SceneSpec = section.value
    spec.source = text
    return spec


def _parse(text: str, file: str | None, start: str) -> Any:
    try:
        tree = _parser().parse(text, start=start)
    except UnexpectedInput as exc:
        # An unsupported requirement explains most later syntax errors (":functions",
        # "increase", durative actions), so it is the better message.
        _check_requirement_text(text, file)
        raise _syntax_error(exc, text, file) from None
    except lark.exceptions.LarkError as exc:  # pragma: no cover - defensive
        raise TampError(f"cannot parse: {exc}", file=file, source=text) from None
    try:
        return _Builder(file).transform(tree)
    except VisitError as exc:
        if isinstance(exc.orig_exc, TampError):
            raise exc.orig_exc.with_source(file, text) from None
        raise TampError(f"cannot parse: {exc.orig_exc}", file=file, source=text) from None
    except RecursionError:
        depth, pos = _deepest(text, file)
        raise TampError(f"formula nested too deeply ({depth} levels of parentheses)", pos, source=text) from None


def _check_requirement_text(text: str, file: str | None) -> None:
    for section in re.finditer(r"\(\s*:requirements\b([^()]*)", text, re.IGNORECASE):
        for req in re.finditer(r":[A-Za-z][A-Za-z0-9_\-]*", section.group(1)):
            if req.group(0).lower() not in SUPPORTED_REQUIREMENTS:
                offset = section.start(1) + req.start()
                line = text.count("\n", 0, offset) + 1
                column = offset - (text.rfind("\n", 0, offset) + 1) + 1
                raise TampError(_unsupported(req.group(0)), SourcePos(file, line, column), source=text)


def _unsupported(requirement: str) -> str:
    return f"unsupported requirement {requirement.lower()} (supported: {' '.join(SUPPORTED_REQUIREMENTS)})"


def _describe(terminal: str) -> str:
    if terminal in _TERMINAL_NAMES:
        return _TERMINAL_NAMES[terminal]
    try:
        pattern = _parser().get_terminal(terminal).pattern
    except KeyError:
        return terminal.lower()
    if pattern.type == "str":
        return f"'{pattern.value}'"
    keyword = _KEYWORD_PATTERN.fullmatch(pattern.value)
    return f"'{keyword.group(1)}'" if keyword else terminal.lower()


# Keyword terminals are regexes ending in a word-boundary lookahead: ":goal(?!...)".
_KEYWORD_PATTERN = re.compile(r"(:?[a-z\-]+)\(\?!.*\)")


def _end_position(exc: UnexpectedInput, file: str | None) -> SourcePos:
    """Just after the last token (lark's end token borrows its position), else 1:1."""
    token = getattr(exc, "token", None)
    if token is not None and getattr(token, "end_line", None) is not None:
        return SourcePos(file, token.end_line, token.end_column)
    return SourcePos(file, 1, 1)


_WORD = re.compile(r"[:?]?[A-Za-z0-9_\-]+")
_NUMBER_WORD = re.compile(r"[+\-]?\.?\d[A-Za-z0-9_.\-]*")  # "0.025m", "1.5.3": a number run into more


def _did_you_mean(word: str, allowed: list[str]) -> str:
    """`` (did you mean ':effect'?)`` when an allowed keyword starts the misspelt word."""
    keywords = [a.strip("'") for a in allowed if a.startswith("'") and len(a) > 3]
    close = [k for k in keywords if word.lower().startswith(k) or k.startswith(word.lower())]
    return f" (did you mean {max(close, key=len)!r}?)" if close else ""


def _offset_position(text: str, offset: int, file: str | None) -> SourcePos:
    line = text.count("\n", 0, offset) + 1
    return SourcePos(file, line, offset - (text.rfind("\n", 0, offset) + 1) + 1)


def _syntax_error(exc: UnexpectedInput, text: str, file: str | None) -> TampError:
    token = getattr(exc, "token", None)
    at_end = isinstance(exc, UnexpectedEOF) or getattr(token, "type", None) == "$END"
    if isinstance(exc, UnexpectedCharacters):
        char = text[exc.pos_in_stream] if exc.pos_in_stream < len(text) else "?"
        pos = SourcePos(file, exc.line, exc.column)
        if char == '"':
            return TampError("unterminated string (no closing '\"')", pos, source=text)
        allowed = sorted({_describe(t) for t in exc.allowed or ()})
        word = _NUMBER_WORD.match(text, exc.pos_in_stream) or _WORD.match(text, exc.pos_in_stream)
        if word is not None and len(word.group(0)) > 1:  # a whole word no terminal accepts here
            suggestion = _did_you_mean(word.group(0), allowed)
            return TampError(f"unexpected {word.group(0)!r}{suggestion or _expected(allowed)}", pos, source=text)
        return TampError(f"unexpected character {char!r}{_expected(allowed)}", pos, source=text)
    expected = sorted({_describe(t) for t in getattr(exc, "expected", ()) or ()})
    hint = _expected(expected)
    if at_end:
        depth = _unclosed(text)
        what = f" ({depth} unclosed '(')" if depth > 0 else ""
        return TampError(f"unexpected end of file{what}{hint}", _end_position(exc, file), source=text)
    assert isinstance(exc, UnexpectedToken)
    pos = SourcePos(file, exc.line, exc.column)
    if expected == ["end of file"]:
        early = "; an extra ')' before it may have closed the definition early" if token.value == "(" else ""
        return TampError(f"unexpected {token.value!r} after the end of the (define ...) form{early}", pos, source=text)
    return TampError(f"unexpected {token.value!r}{_did_you_mean(str(token.value), expected) or hint}", pos, source=text)


def _expected(names: list[str]) -> str:
    return "; expected " + ", ".join(names[:8]) + (" ..." if len(names) > 8 else "") if names else ""


_PARENS = re.compile(r'"(?:\\.|[^"\\])*"|;[^\n]*|[()]')  # parentheses outside strings and comments


def _unclosed(text: str) -> int:
    depth = 0
    for match in _PARENS.finditer(text):
        depth += {"(": 1, ")": -1}.get(match.group(0), 0)
    return depth


def _deepest(text: str, file: str | None) -> tuple[int, SourcePos]:
    """The maximum nesting depth and the position of the first '(' that reaches it."""
    depth, best, where = 0, 0, 0
    for match in _PARENS.finditer(text):
        depth += {"(": 1, ")": -1}.get(match.group(0), 0)
        if depth > best:
            best, where = depth, match.start()
    return best, _offset_position(text, where, file)


# ---------------------------------------------------------------------- tree -> model


def _pos(file: str | None, item: Token | Any) -> SourcePos | None:
    line = getattr(item, "line", None)
    if line is None:
        meta = getattr(item, "meta", None)
        if meta is None or getattr(meta, "empty", True):
            return None
        return SourcePos(file, meta.line, meta.column)
    return SourcePos(file, line, item.column)


class _TypeMarker:
    def __init__(self, name: str, pos: SourcePos | None) -> None:
        self.name, self.pos = name, pos


class _Section:
    """A parsed section: its keyword (for duplicate detection), value and position."""

    def __init__(self, key: str, value: Any, pos: SourcePos | None) -> None:
        self.key, self.value, self.pos = key, value, pos


@v_args(meta=True)
class _Builder(Transformer):
    def __init__(self, file: str | None) -> None:
        super().__init__(visit_tokens=False)
        self.file = file
        self.text_pos: dict[str, SourcePos | None] = {}  # "skill NAME" / "predicate NAME" -> its :text

    def _p(self, meta: Any) -> SourcePos | None:
        return SourcePos(self.file, meta.line, meta.column) if not meta.empty else None

    def _tp(self, token: Token) -> SourcePos:
        return SourcePos(self.file, token.line, token.column)

    # -- typed lists ---------------------------------------------------------
    def type_marker(self, meta: Any, children: list) -> _TypeMarker:
        name = children[1]
        if isinstance(name, Token):
            return _TypeMarker(name.value.lower(), self._tp(name))
        return name

    def either(self, meta: Any, children: list) -> _TypeMarker:
        raise TampError("'either' types are not supported; declare a common supertype instead", self._p(meta))

    def typed_list(self, meta: Any, children: list) -> list[tuple[Token, str, bool]]:
        """Group names into ``(token, type, typed?)`` triples."""
        out: list[tuple[Token, str, bool]] = []
        pending: list[Token] = []
        for item in children:
            if isinstance(item, _TypeMarker):
                if not pending:
                    raise TampError(f"'- {item.name}' has no names before it", item.pos)
                out.extend((tok, item.name, True) for tok in pending)
                pending = []
            else:
                pending.append(item)
        out.extend((tok, "object", False) for tok in pending)
        return out

    def _params(self, items: list[tuple[Token, str, bool]], what: str, allow_repeats: bool = False) -> tuple[Parameter, ...]:
        params: list[Parameter] = []
        seen: set[str] = set()
        for tok, type_name, _ in items:
            if tok.type != "VARIABLE":
                raise TampError(f"expected a variable (?name) in {what}, found {tok.value!r}", self._tp(tok))
            name = tok.value.lower()
            if name in seen and not allow_repeats:
                raise TampError(f"duplicate parameter {name} in {what}", self._tp(tok))
            seen.add(name)
            params.append(Parameter(name, type_name, self._tp(tok)))
        return tuple(params)

    def _names(self, items: list[tuple[Token, str, bool]], what: str) -> list[tuple[str, str, SourcePos]]:
        out = []
        for tok, type_name, _ in items:
            if tok.type != "NAME":
                raise TampError(f"expected a name in {what}, found variable {tok.value!r}", self._tp(tok))
            out.append((tok.value.lower(), type_name, self._tp(tok)))
        return out

    # -- formulas ------------------------------------------------------------
    def _term(self, tok: Token) -> str:
        return tok.value.lower()

    def atom(self, meta: Any, children: list) -> Atom:
        name, *args = children
        return Atom(name.value.lower(), tuple(self._term(a) for a in args), self._p(meta))

    def and_gd(self, meta: Any, children: list) -> And:
        return And(tuple(children), self._p(meta))

    def or_gd(self, meta: Any, children: list) -> Or:
        return Or(tuple(children), self._p(meta))

    def not_gd(self, meta: Any, children: list) -> Not:
        return Not(children[0], self._p(meta))

    def imply_gd(self, meta: Any, children: list) -> Imply:
        return Imply(children[0], children[1], self._p(meta))

    def exists_gd(self, meta: Any, children: list) -> Exists:
        return Exists(self._params(children[0], "exists"), children[1], self._p(meta))

    def forall_gd(self, meta: Any, children: list) -> Forall:
        return Forall(self._params(children[0], "forall"), children[1], self._p(meta))

    def equals(self, meta: Any, children: list) -> Equals:
        return Equals(self._term(children[0]), self._term(children[1]), self._p(meta))

    def empty(self, meta: Any, children: list) -> None:
        return None

    # -- effects -------------------------------------------------------------
    def _literal(self, item: Any) -> Any:
        return Literal(item, False, item.pos) if isinstance(item, Atom) else item

    def del_effect(self, meta: Any, children: list) -> Literal:
        return Literal(children[0], True, self._p(meta))

    def and_effect(self, meta: Any, children: list) -> AndEffect:
        return AndEffect(tuple(self._literal(c) for c in children), self._p(meta))

    and_cond_effect = and_effect

    def forall_effect(self, meta: Any, children: list) -> ForallEffect:
        return ForallEffect(self._params(children[0], "forall"), self._effect(children[1]), self._p(meta))

    def when_effect(self, meta: Any, children: list) -> When:
        return When(children[0], self._effect(children[1]), self._p(meta))

    def _effect(self, item: Any) -> Any:
        if item is None:
            return AndEffect(())
        return self._literal(item)

    # -- domain --------------------------------------------------------------
    def requirements(self, meta: Any, children: list) -> _Section:
        reqs = []
        for tok in children:
            req = tok.value.lower()
            if req not in SUPPORTED_REQUIREMENTS:
                raise TampError(_unsupported(tok.value), self._tp(tok))
            reqs.append(req)
        return _Section("requirements", tuple(reqs), self._p(meta))

    def types(self, meta: Any, children: list) -> _Section:
        return _Section("types", self._names(children[0], ":types"), self._p(meta))

    def constants(self, meta: Any, children: list) -> _Section:
        return _Section("constants", self._names(children[0], ":constants"), self._p(meta))

    def text(self, meta: Any, children: list) -> _Section:
        raw = children[0].value
        return _Section("text", _unquote(raw), self._p(meta))

    def predicate_decl(self, meta: Any, children: list) -> Predicate:
        name = children[0]
        params = self._params(children[1], f"predicate {name.value.lower()}", allow_repeats=True)
        text = children[2].value if len(children) > 2 else None
        if len(children) > 2:
            self.text_pos[f"predicate {name.value.lower()}"] = children[2].pos
        return Predicate(name.value.lower(), params, text, self._tp(name))

    def predicates(self, meta: Any, children: list) -> _Section:
        return _Section("predicates", children, self._p(meta))

    def parameters(self, meta: Any, children: list) -> _Section:
        return _Section("parameters", children[0], self._p(meta))

    def precondition(self, meta: Any, children: list) -> _Section:
        return _Section("precondition", children[0] if children else None, self._p(meta))

    def effect_field(self, meta: Any, children: list) -> _Section:
        return _Section("effect", self._effect(children[0] if children else None), self._p(meta))

    def skill(self, meta: Any, children: list) -> Skill:
        keyword, name, *fields = children
        skill_name = name.value.lower()
        skill = Skill(skill_name, pos=self._tp(name))
        seen: set[str] = set()
        for section in fields:
            if section.key in seen:
                raise TampError(f"duplicate :{section.key} in skill {skill_name}", section.pos)
            seen.add(section.key)
            if section.key == "parameters":
                skill.parameters = self._params(section.value, f"skill {skill_name}")
            elif section.key == "precondition":
                if section.value is not None:
                    skill.precondition = section.value
            elif section.key == "effect":
                skill.effect = section.value
            elif section.key == "text":
                skill.text = section.value
                self.text_pos[f"skill {skill_name}"] = section.pos
        return skill

    def domain(self, meta: Any, children: list) -> Domain:
        name, *items = children
        domain = Domain(name.value.lower(), file=self.file)
        domain.positions["define"] = self._p(meta)
        domain.positions["name"] = self._tp(name)
        for where, pos in self.text_pos.items():
            domain.positions[f"text {where}"] = pos
        seen: dict[str, SourcePos | None] = {}
        for item in items:
            if isinstance(item, Skill):
                if item.name in domain.skills:
                    raise TampError(f"duplicate skill {item.name}", item.pos)
                domain.skills[item.name] = item
                continue
            if item.key in seen:
                raise TampError(f"duplicate (:{item.key} ...) section", item.pos)
            seen[item.key] = item.pos
            domain.positions[item.key] = item.pos
            if item.key == "requirements":
                domain.requirements = item.value
            elif item.key == "types":
                for type_name, parent, pos in item.value:
                    if type_name in domain.types:
                        if type_name == "object" and parent == "object":
                            continue
                        raise TampError(f"duplicate type {type_name}", pos)
                    domain.types[type_name] = parent
                    domain.positions[f"type {type_name}"] = pos
            elif item.key == "constants":
                _add_objects(domain.constants, domain.positions, item.value, "constant")
            elif item.key == "predicates":
                for pred in item.value:
                    if pred.name in domain.predicates:
                        raise TampError(f"duplicate predicate {pred.name}", pred.pos)
                    domain.predicates[pred.name] = pred
        return domain

    # -- problem -------------------------------------------------------------
    def problem_domain(self, meta: Any, children: list) -> _Section:
        return _Section("domain", (children[0].value.lower(), self._tp(children[0])), self._p(meta))

    def objects(self, meta: Any, children: list) -> _Section:
        return _Section("objects", self._names(children[0], ":objects"), self._p(meta))

    def ground_atom(self, meta: Any, children: list) -> Atom:
        name, *args = children
        return Atom(name.value.lower(), tuple(a.value.lower() for a in args), self._p(meta))

    def negative_init(self, meta: Any, children: list) -> Literal:
        return Literal(children[0], True, self._p(meta))

    def init(self, meta: Any, children: list) -> _Section:
        return _Section("init", children, self._p(meta))

    def goal(self, meta: Any, children: list) -> _Section:
        return _Section("goal", children[0] if children else None, self._p(meta))

    def instruction(self, meta: Any, children: list) -> _Section:
        return _Section("instruction", _unquote(children[0].value), self._p(meta))

    # -- scene ---------------------------------------------------------------
    def s_list(self, meta: Any, children: list) -> "_SList":
        return _SList(tuple(self._s_item(c) for c in children), self._p(meta))

    def _s_item(self, item: Any) -> "_SExpr":
        if not isinstance(item, Token):
            return item
        pos = self._tp(item)
        if item.type == "NUMBER":
            value = float(item.value)
            if not math.isfinite(value):
                raise TampError(f"number {item.value} is out of range", pos)
            return _SAtom("NUMBER", item.value, pos, value)
        if item.type == "STRING":
            return _SAtom("STRING", _unquote(item.value), pos)
        return _SAtom(item.type, item.value.lower(), pos)

    def scene(self, meta: Any, children: list) -> _Section:
        pos = self._p(meta)
        return _Section("scene", _SceneReader(self.file).read([self._s_item(c) for c in children], pos), pos)

    def scene_file(self, meta: Any, children: list) -> _Section:
        return _Section("scene-file", (_unquote(children[0].value), self._tp(children[0])), self._p(meta))

    def problem(self, meta: Any, children: list) -> Problem:
        name, *items = children
        problem = Problem(name.value.lower(), domain=Domain("?"), file=self.file)
        problem.positions["define"] = self._p(meta)
        seen: set[str] = set()
        for item in items:
            if item.key in seen:
                raise TampError(f"duplicate (:{item.key} ...) section", item.pos)
            seen.add(item.key)
            problem.positions[item.key] = item.pos
            if item.key == "domain":
                problem.domain_name, problem.positions["domain"] = item.value
            elif item.key == "requirements":
                problem.requirements = item.value
            elif item.key == "objects":
                _add_objects(problem.objects, problem.positions, item.value, "object")
            elif item.key == "init":
                problem.init = [a for a in item.value if isinstance(a, Atom)]
                problem.negative_init = [lit.atom for lit in item.value if isinstance(lit, Literal)]
            elif item.key == "goal":
                if item.value is not None:
                    problem.goal = item.value
            elif item.key == "instruction":
                problem.instruction = item.value
            elif item.key == "scene":
                problem.scene = item.value
            elif item.key == "scene-file":
                problem.scene_file, problem.positions["scene-file path"] = item.value
            if {"scene", "scene-file"} <= seen:
                raise TampError("a problem has either (:scene ...) or (:scene-file ...), not both", item.pos)
        if "domain" not in seen:
            raise TampError(f"problem {problem.name} has no (:domain NAME) section", problem.positions["define"])
        return problem

    def start(self, meta: Any, children: list) -> Any:
        return children[0]


def _add_objects(target: dict[str, str], positions: dict, items, kind: str) -> None:
    """Add typed ``(name, type, pos)`` items to ``target``; a repeated name is an error."""
    for name, type_name, pos in items:
        if name in target:
            raise TampError(f"duplicate {kind} {name}", pos)
        target[name] = type_name
        positions[f"object {name}"] = pos


def _unquote(raw: str) -> str:
    return re.sub(r"\\(.)", r"\1", raw[1:-1])


# ---------------------------------------------------------------------- scenes


@dataclass(frozen=True)
class _SAtom:
    """A scene token: ``kind`` is NAME, NUMBER, STRING or FIELD; names and fields are lower case."""

    kind: str
    text: str
    pos: SourcePos | None
    number: float = 0.0


@dataclass(frozen=True)
class _SList:
    """A parenthesised scene list; ``pos`` is its ``(``."""

    items: tuple["_SExpr", ...]
    pos: SourcePos | None


_SExpr = Union[_SAtom, _SList]

_SHAPE_FIELDS = (":box", ":cylinder", ":sphere", ":mesh", ":compound")
_PLACEMENT_FIELDS = (":pose", ":yaw", ":rpy", ":color", ":scale")
_ROBOT_FIELDS = (":base", ":yaw", ":urdf", ":q")
_PART_FIELDS = (":at", ":yaw", ":rpy", ":scale")
_PART_SHAPES = ("box", "cylinder", "sphere", "mesh")


def _show(expr: _SExpr) -> str:
    """A short rendering of a scene expression for messages."""
    if isinstance(expr, _SAtom):
        return f'"{expr.text}"' if expr.kind == "STRING" else expr.text
    if not expr.items:
        return "()"
    head = expr.items[0]
    return f"({_show(head)} ...)" if isinstance(head, _SAtom) else "(...)"


def _is_uniform(expr: _SExpr) -> bool:
    return isinstance(expr, _SList) and bool(expr.items) and _is_name(expr.items[0], "uniform")


def _is_name(expr: _SExpr, text: str | None = None) -> bool:
    return isinstance(expr, _SAtom) and expr.kind == "NAME" and (text is None or expr.text == text)


def _positive(value: float) -> str | None:
    return None if value > 0 else "must be positive"


def _unit(value: float) -> str | None:
    return None if 0 <= value <= 1 else "must be between 0 and 1"


_Check = Callable[[float], "str | None"]


class _SceneReader:
    """Reads the entries of ``(:scene ...)`` into a :class:`SceneSpec`.

    The syntax (names and keywords are case-insensitive; ``;`` starts a comment)::

        (:scene
          (robot panda :base (0 0 0) :yaw 0)            ; or any name with :urdf "path" :q (...)
          (fixed table :box (1.6 1.2 0.04) :pose (0.4 0 -0.02) :color (0.8 0.7 0.6 1))
          (fixed rack :compound ((box (0.22 0.5 0.02) :at (0 0 0.1))
                                 (box (0.02 0.02 0.1) :at (0.1 0.24 0.05)))
                      :pose (0.6 -0.1 0))
          (movable red :box (0.05 0.05 0.05) :pose ((uniform 0.35 0.55) (uniform -0.2 0.2) 0.025)
                       :yaw (uniform -0.5 0.5) :color red)
          (movable mug :mesh "meshes/mug.obj" :scale 1.0 :pose (0.5 0.3 0))
          (movable can :cylinder (0.03 0.1) :pose (0.4 0.2 0.05))     ; radius height
          (movable ball :sphere 0.03 :pose (0.3 -0.2 0.03)))          ; radius

    Entries are ``robot`` (at most one; default: a Panda at the origin), ``fixed`` and
    ``movable`` bodies. A body has exactly one shape (``:box (X Y Z)`` full extents,
    ``:cylinder (RADIUS HEIGHT)``, ``:sphere RADIUS``, ``:mesh "file"`` with optional
    ``:scale S``, or ``:compound (PART ...)`` whose parts are ``(box (X Y Z) ...)``,
    ``(cylinder (R H) ...)``, ``(sphere R ...)`` or ``(mesh "file" :scale S ...)`` placed
    with ``:at (X Y Z)`` and ``:yaw`` / ``:rpy (R P Y)``), and optionally ``:pose (X Y Z)``
    (the centre of a primitive; default the origin), ``:yaw A`` or ``:rpy (R P Y)``
    (radians) and ``:color`` (a name of :data:`~tamp.geometry.scene_spec.COLORS` or
    ``(R G B)`` / ``(R G B A)`` in [0, 1]). Any number may be ``(uniform LO HI)``.
    """

    def __init__(self, file: str | None) -> None:
        self.file = file

    def read(self, entries: list[_SExpr], pos: SourcePos | None) -> SceneSpec:
        from tamp.geometry.scene_spec import SceneSpec

        base_dir = Path(self.file).parent if self.file is not None else None
        spec = SceneSpec(pos=pos, file=self.file, base_dir=base_dir)
        names: set[str] = set()
        robot_seen = False
        for entry in entries:
            if not isinstance(entry, _SList) or not entry.items or not _is_name(entry.items[0]):
                raise TampError(
                    f"expected a scene entry (robot NAME ...), (fixed NAME ...) or (movable NAME ...), found {_show(entry)}",
                    entry.pos,
                )
            head = entry.items[0]
            assert isinstance(head, _SAtom)
            if head.text == "robot":
                if robot_seen:
                    raise TampError("duplicate robot entry (a scene has one robot)", head.pos)
                robot_seen = True
                robot = self._robot(entry)
                if robot.name in names:
                    raise TampError(f"duplicate scene name {robot.name}", robot.pos)
                names.add(robot.name)
                spec.robot = robot
            elif head.text in ("fixed", "movable"):
                body = self._body(entry, head.text)
                if body.name in names:
                    raise TampError(f"duplicate body {body.name}", body.pos)
                names.add(body.name)
                spec.bodies[body.name] = body
            else:
                raise TampError(f"unknown scene entry {head.text} (expected robot, fixed or movable)", head.pos)
        return spec

    # -- entries ---------------------------------------------------------------
    def _name(self, entry: _SList, kind: str) -> _SAtom:
        if len(entry.items) < 2 or not _is_name(entry.items[1]):
            where = entry.items[1].pos if len(entry.items) > 1 else entry.pos
            found = f", found {_show(entry.items[1])}" if len(entry.items) > 1 else ""
            raise TampError(f"expected a name after {kind}{found}", where)
        name = entry.items[1]
        assert isinstance(name, _SAtom)
        return name

    def _robot(self, entry: _SList) -> RobotSpec:
        from tamp.geometry.scene_spec import ROBOT_MODELS, ZERO3, RobotSpec

        name = self._name(entry, "robot")
        where = f"robot {name.text}"
        fields = self._fields(entry.items[2:], _ROBOT_FIELDS, where)
        model = ROBOT_MODELS.get(name.text)
        if ":urdf" in fields:
            urdf = self._string(fields[":urdf"], ":urdf")
        elif model is not None:
            urdf = model[0]
        else:
            known = " ".join(sorted(ROBOT_MODELS))
            raise TampError(f"unknown robot model {name.text} (known: {known}); give its URDF with :urdf \"path\"", name.pos)
        if ":q" in fields:
            q = self._vector(fields[":q"][1], None, ":q", "joint values")
        elif model is not None:
            q = model[1]
        else:
            raise TampError(f"{where} needs :q (its home joint values) with a custom :urdf", name.pos)
        base = self._vector(fields[":base"][1], 3, ":base", "x y z") if ":base" in fields else ZERO3
        yaw = self._value(fields[":yaw"][1], ":yaw") if ":yaw" in fields else 0.0
        return RobotSpec(name.text, urdf, base, yaw, q, name.pos)

    def _body(self, entry: _SList, kind: str) -> BodySpec:
        from tamp.geometry.scene_spec import DEFAULT_COLOR, ZERO3, BodySpec

        name = self._name(entry, kind)
        where = f"{kind} {name.text}"
        fields = self._fields(entry.items[2:], _SHAPE_FIELDS + _PLACEMENT_FIELDS, where)
        shapes = [key for key in fields if key in _SHAPE_FIELDS]
        if not shapes:
            raise TampError(f"{where} has no shape ({' '.join(_SHAPE_FIELDS)})", name.pos)
        if len(shapes) > 1:
            raise TampError(f"{where} has two shapes, {shapes[0]} and {shapes[1]}", fields[shapes[1]][0].pos)
        shape = self._shape(shapes[0], fields, where)
        position = self._vector(fields[":pose"][1], 3, ":pose", "x y z") if ":pose" in fields else ZERO3
        color = self._color(fields[":color"][1]) if ":color" in fields else DEFAULT_COLOR
        return BodySpec(name.text, shape, position, self._rpy(fields, where), kind == "movable", color, name.pos)

    # -- fields ----------------------------------------------------------------
    def _fields(self, items: tuple[_SExpr, ...], allowed: tuple[str, ...], where: str) -> dict[str, tuple[_SAtom, _SExpr]]:
        """``:key value`` pairs by key; unknown, duplicate and value-less keys are errors."""
        out: dict[str, tuple[_SAtom, _SExpr]] = {}
        i = 0
        while i < len(items):
            key = items[i]
            if not isinstance(key, _SAtom) or key.kind != "FIELD":
                raise TampError(f"expected a field ({' '.join(allowed)}) in {where}, found {_show(key)}", key.pos)
            if key.text not in allowed:
                raise TampError(f"unknown field {key.text} in {where} (expected one of {' '.join(allowed)})", key.pos)
            if key.text in out:
                raise TampError(f"duplicate {key.text} in {where}", key.pos)
            value = items[i + 1] if i + 1 < len(items) else None
            if value is None or (isinstance(value, _SAtom) and value.kind == "FIELD"):
                raise TampError(f"{key.text} in {where} has no value", key.pos)
            out[key.text] = (key, value)
            i += 2
        return out

    def _rpy(self, fields: dict[str, tuple[_SAtom, _SExpr]], where: str) -> tuple[Value, Value, Value]:
        from tamp.geometry.scene_spec import ZERO3

        if ":yaw" in fields and ":rpy" in fields:
            later = max(fields[":yaw"][0], fields[":rpy"][0], key=lambda k: (k.pos.line, k.pos.column) if k.pos else (0, 0))
            raise TampError(f"{where} has both :yaw and :rpy; give one", later.pos)
        if ":rpy" in fields:
            return self._vector(fields[":rpy"][1], 3, ":rpy", "roll pitch yaw")
        if ":yaw" in fields:
            return (0.0, 0.0, self._value(fields[":yaw"][1], ":yaw"))
        return ZERO3

    def _string(self, field: tuple[_SAtom, _SExpr], what: str) -> str:
        value = field[1]
        if not isinstance(value, _SAtom) or value.kind != "STRING":
            raise TampError(f"{what} takes a quoted file name, found {_show(value)}", value.pos)
        return value.text

    # -- shapes ----------------------------------------------------------------
    def _shape(self, keyword: str, fields: dict[str, tuple[_SAtom, _SExpr]], where: str) -> ShapeSpec:
        from tamp.geometry.scene_spec import CompoundSpec

        key, value = fields[keyword]
        if ":scale" in fields and keyword != ":mesh":
            raise TampError(f":scale applies to :mesh shapes, not {keyword} (in {where})", fields[":scale"][0].pos)
        if keyword == ":compound":
            if not isinstance(value, _SList) or _is_uniform(value):
                raise TampError(f":compound takes a list of parts such as ((box (X Y Z) :at (X Y Z)) ...), found {_show(value)}", value.pos)
            if not value.items:
                raise TampError(f":compound in {where} has no parts", value.pos)
            return CompoundSpec(tuple(self._part(part) for part in value.items))
        scale = fields.get(":scale")
        return self._primitive(keyword.lstrip(":"), value, scale[1] if scale else None)

    def _primitive(self, kind: str, value: _SExpr, scale: _SExpr | None) -> PrimitiveSpec:
        from tamp.geometry.scene_spec import BoxSpec, CylinderSpec, MeshSpec, SphereSpec

        label = f":{kind}"
        if kind == "box":
            return BoxSpec(self._vector(value, 3, label, "x y z sizes", _positive, "box size"))  # type: ignore[arg-type]
        if kind == "cylinder":
            radius, height = self._vector(value, 2, label, "radius height", _positive, "cylinder size")
            return CylinderSpec(radius, height)
        if kind == "sphere":
            return SphereSpec(self._value(value, "sphere radius", _positive))
        if not isinstance(value, _SAtom) or value.kind != "STRING":
            raise TampError(f"{label} takes a quoted file name, found {_show(value)}", value.pos)
        factor = self._value(scale, ":scale", _positive) if scale is not None else 1.0
        return MeshSpec(value.text, factor, value.pos)

    def _part(self, part: _SExpr) -> PartSpec:
        from tamp.geometry.scene_spec import ZERO3, PartSpec

        example = "(box (X Y Z) :at (X Y Z))"
        if not isinstance(part, _SList) or not part.items or not _is_name(part.items[0]):
            raise TampError(f"expected a compound part such as {example}, found {_show(part)}", part.pos)
        head = part.items[0]
        assert isinstance(head, _SAtom)
        if head.text not in _PART_SHAPES:
            raise TampError(f"unknown shape {head.text} in :compound (expected {', '.join(_PART_SHAPES)})", head.pos)
        if len(part.items) < 2:
            raise TampError(f"{head.text} part has no size", part.pos)
        fields = self._fields(part.items[2:], _PART_FIELDS, f"{head.text} part")
        if ":scale" in fields and head.text != "mesh":
            raise TampError(f":scale applies to mesh parts, not {head.text}", fields[":scale"][0].pos)
        scale = fields.get(":scale")
        shape = self._primitive(head.text, part.items[1], scale[1] if scale else None)
        at = self._vector(fields[":at"][1], 3, ":at", "x y z") if ":at" in fields else ZERO3
        return PartSpec(shape, at, self._rpy(fields, f"{head.text} part"))

    def _color(self, value: _SExpr) -> tuple[Value, Value, Value, Value]:
        from tamp.geometry.scene_spec import COLORS

        if _is_name(value):
            assert isinstance(value, _SAtom)
            if value.text not in COLORS:
                raise TampError(f"unknown color {value.text} (known: {' '.join(COLORS)}; or (R G B A))", value.pos)
            return COLORS[value.text]
        if not isinstance(value, _SList) or _is_uniform(value) or len(value.items) not in (3, 4):
            count = f"got {len(value.items)}" if isinstance(value, _SList) and not _is_uniform(value) else f"found {_show(value)}"
            raise TampError(f":color takes a color name or 3-4 numbers (r g b [a]), {count}", value.pos)
        rgba = tuple(self._value(v, "color component", _unit) for v in value.items)
        return rgba if len(rgba) == 4 else (*rgba, 1.0)  # type: ignore[return-value]

    # -- numbers ---------------------------------------------------------------
    def _vector(
        self, value: _SExpr, n: int | None, label: str, names: str, check: _Check | None = None, what: str | None = None
    ) -> tuple[Value, ...]:
        """``n`` numbers in parentheses (one or more when ``n`` is None), e.g. ``:pose (x y z)``.

        ``label`` names the field in messages, ``names`` the numbers it wants, ``what`` one
        number (for ``check`` failures such as a negative size).
        """
        wanted = f"{n} numbers ({names})" if n is not None else f"a list of numbers ({names})"
        if not isinstance(value, _SList) or _is_uniform(value):
            raise TampError(f"{label} takes {wanted}, found {_show(value)}", value.pos)
        if (n is not None and len(value.items) != n) or not value.items:
            raise TampError(f"{label} takes {wanted}, got {len(value.items)}", value.pos)
        return tuple(self._value(item, what or f"{label} value", check) for item in value.items)

    def _value(self, expr: _SExpr, what: str, check: _Check | None = None) -> Value:
        """A number or ``(uniform LO HI)``; ``check`` (e.g. positive) applies to both bounds."""
        from tamp.geometry.scene_spec import Uniform

        if isinstance(expr, _SAtom) and expr.kind == "NUMBER":
            self._check(expr, expr.number, what, check)
            return expr.number
        if _is_uniform(expr):
            assert isinstance(expr, _SList)
            bounds = expr.items[1:]
            if len(bounds) != 2 or not all(isinstance(b, _SAtom) and b.kind == "NUMBER" for b in bounds):
                raise TampError(f"(uniform LO HI) takes 2 numbers, found {' '.join(_show(b) for b in bounds) or 'none'}", expr.pos)
            low, high = bounds
            assert isinstance(low, _SAtom) and isinstance(high, _SAtom)
            if low.number > high.number:
                raise TampError(f"(uniform {low.text} {high.text}): the low bound is above the high bound", expr.pos)
            self._check(low, low.number, what, check)
            self._check(high, high.number, what, check)
            return Uniform(low.number, high.number, expr.pos)
        raise TampError(f"expected a number or (uniform LO HI) for {what}, found {_show(expr)}", expr.pos)

    @staticmethod
    def _check(atom: _SAtom, value: float, what: str, check: _Check | None) -> None:
        problem = check(value) if check is not None else None
        if problem is not None:
            raise TampError(f"{what} {problem}, got {atom.text}", atom.pos)

"""Parse PDDL text into :class:`Domain` and :class:`Problem` objects (lark, LALR).

Every failure, syntactic or semantic, surfaces as :class:`~tamp.errors.TampError`
with file, line and column.

A problem's ``(:scene ...)`` section is parsed as plain s-expressions by the grammar and
read into a :class:`~tamp.geometry.scene_spec.SceneSpec` by :class:`~tamp.lang.scene_reader.SceneReader`;
the syntax is documented there.
"""

from __future__ import annotations

import math
import re
from functools import cache
from pathlib import Path
from typing import TYPE_CHECKING, Any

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
from tamp.lang.scene_reader import SAtom, SceneReader, SList
from tamp.model.domain import SUPPORTED_REQUIREMENTS

if TYPE_CHECKING:
    # Imported where scenes are read instead: symbolic problems never load the geometry model.
    from tamp.geometry.scene_spec import SceneSpec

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


def parser_cache_file(grammar: str) -> str | bool:
    """Where the built parser is cached: a file in a folder only this user can write
    (``$XDG_CACHE_HOME/tamp/lark``, else ``~/.cache/tamp/lark``), named by the grammar's and
    lark's versions; ``False`` (no cache) when no such folder can be had.

    Lark's own ``cache=True`` keeps the pickle at a predictable path in the shared temp
    folder and unpickles it before checking its hash, so another local user could plant
    code there (lark-parser/lark PR #1628). A folder that is ours and closed to others
    cannot be planted in."""
    import hashlib
    import os
    import sys

    root = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "tamp" / "lark"
    try:
        root.mkdir(mode=0o700, parents=True, exist_ok=True)
        for folder in (root, root.parent):
            info = folder.stat()
            if info.st_uid != os.getuid() or info.st_mode & 0o022:  # not ours, or others may write
                return False
        if root.stat().st_mode & 0o077:
            root.chmod(0o700)
    except OSError:
        return False
    key = hashlib.sha256(f"{grammar}\0{lark.__version__}\0{sys.version_info[:2]}".encode()).hexdigest()[:24]
    return str(root / f"pddl-{key}.lark")


@cache
def _parser() -> Lark:
    grammar = GRAMMAR.read_text()
    return Lark(
        grammar,
        parser="lalr",
        start=["start", "gd", "effect", "scene"],
        propagate_positions=True,
        maybe_placeholders=False,
        cache=parser_cache_file(grammar),  # ~5 ms to load instead of ~50 ms to build
    )


# ---------------------------------------------------------------------- entry points


def parse_domain(text: str, file: str | None = None) -> Domain:
    """Parse a domain file's text (no semantic checks; see :func:`tamp.lang.loader.load_domain`)."""
    result = _parse(text, file, "start")
    if not isinstance(result, Domain):
        raise TampError("expected a domain, found a problem", result.positions.get("define"), file=file, source=text)
    result.spelling = written_spellings(text)
    return result


def parse_problem(text: str, domain: Domain, file: str | None = None) -> Problem:
    """Parse a problem file's text against ``domain`` (no semantic checks)."""
    result = _parse(text, file, "start")
    if not isinstance(result, Problem):
        raise TampError("expected a problem, found a domain", result.positions.get("define"), file=file, source=text)
    result.domain = domain
    result.spelling = written_spellings(text)
    return result


_NAME = re.compile(r'"(?:\\.|[^"\\])*"|;[^\n]*|[A-Za-z][A-Za-z0-9_\-]*')  # strings and comments match, and are skipped


def written_spellings(text: str) -> dict[str, str]:
    """Lower-case name -> how ``text`` first writes it, for the names it writes with capitals
    (``inCanister``, ``filmA``); names outside strings and comments only."""
    out: dict[str, str] = {}
    for match in _NAME.finditer(text):
        word = match.group(0)
        if word[0] not in "\";" and word != word.lower():
            out.setdefault(word.lower(), word)
    return out


def parse_formula(text: str) -> Any:
    """Parse one goal description, e.g. ``"(and (on ?x ?y) (not (clear ?y)))"``."""
    return _parse(text, None, "gd")


def parse_effect(text: str) -> Any:
    """Parse one effect, e.g. ``"(and (holding ?x) (not (handempty)))"``."""
    result = _parse(text, None, "effect")
    return Literal(result, False, result.pos) if isinstance(result, Atom) else result


def parse_scene(text: str, file: str | None = None) -> SceneSpec:
    """Parse a scene file's text: one ``(:scene ...)`` form (see :class:`SceneReader`)."""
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

    def typed_list(self, meta: Any, children: list) -> list[tuple[Token, str, SourcePos | None]]:
        """Group names into ``(token, type, position of the type name)`` triples (None: untyped)."""
        out: list[tuple[Token, str, SourcePos | None]] = []
        pending: list[Token] = []
        for item in children:
            if isinstance(item, _TypeMarker):
                if not pending:
                    raise TampError(f"'- {item.name}' has no names before it", item.pos)
                out.extend((tok, item.name, item.pos) for tok in pending)
                pending = []
            else:
                pending.append(item)
        out.extend((tok, "object", None) for tok in pending)
        return out

    def _params(
        self, items: list[tuple[Token, str, SourcePos | None]], what: str, allow_repeats: bool = False
    ) -> tuple[Parameter, ...]:
        params: list[Parameter] = []
        seen: set[str] = set()
        for tok, type_name, type_pos in items:
            if tok.type != "VARIABLE":
                raise TampError(f"expected a variable (?name) in {what}, found {tok.value!r}", self._tp(tok))
            name = tok.value.lower()
            if name in seen and not allow_repeats:
                raise TampError(f"duplicate parameter {name} in {what}", self._tp(tok))
            seen.add(name)
            params.append(Parameter(name, type_name, self._tp(tok), type_pos))
        return tuple(params)

    def _names(
        self, items: list[tuple[Token, str, SourcePos | None]], what: str
    ) -> list[tuple[str, str, SourcePos, SourcePos | None]]:
        """``(name, type, position of the name, position of the type name)`` per item."""
        out = []
        for tok, type_name, type_pos in items:
            if tok.type != "NAME":
                raise TampError(f"expected a name in {what}, found variable {tok.value!r}", self._tp(tok))
            out.append((tok.value.lower(), type_name, self._tp(tok), type_pos))
        return out

    # -- formulas ------------------------------------------------------------
    def _term(self, tok: Token) -> str:
        return tok.value.lower()

    def atom(self, meta: Any, children: list) -> Atom:
        name, *args = children
        return Atom(
            name.value.lower(), tuple(self._term(a) for a in args), self._p(meta), self._tp(name), tuple(map(self._tp, args))
        )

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
        left, right = children
        return Equals(self._term(left), self._term(right), self._p(meta), (self._tp(left), self._tp(right)))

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
                for type_name, parent, pos, parent_pos in item.value:
                    if type_name in domain.types:
                        if type_name == "object" and parent == "object":
                            continue
                        raise TampError(f"duplicate type {type_name}", pos)
                    domain.types[type_name] = parent
                    domain.positions[f"type {type_name}"] = pos
                    domain.positions[f"parent {type_name}"] = parent_pos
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
        return Atom(
            name.value.lower(), tuple(a.value.lower() for a in args), self._p(meta), self._tp(name), tuple(map(self._tp, args))
        )

    def negative_init(self, meta: Any, children: list) -> Literal:
        return Literal(children[0], True, self._p(meta))

    def init(self, meta: Any, children: list) -> _Section:
        return _Section("init", children, self._p(meta))

    def goal(self, meta: Any, children: list) -> _Section:
        return _Section("goal", children[0] if children else None, self._p(meta))

    def instruction(self, meta: Any, children: list) -> _Section:
        return _Section("instruction", _unquote(children[0].value), self._p(meta))

    # -- scene ---------------------------------------------------------------
    def s_list(self, meta: Any, children: list) -> "SList":
        return SList(tuple(self._s_item(c) for c in children), self._p(meta))

    def _s_item(self, item: Any) -> "SAtom | SList":
        if not isinstance(item, Token):
            return item
        pos = self._tp(item)
        if item.type == "NUMBER":
            value = float(item.value)
            if not math.isfinite(value):
                raise TampError(f"number {item.value} is out of range", pos)
            return SAtom("NUMBER", item.value, pos, value)
        if item.type == "STRING":
            return SAtom("STRING", _unquote(item.value), pos)
        return SAtom(item.type, item.value.lower(), pos)

    def scene(self, meta: Any, children: list) -> _Section:
        pos = self._p(meta)
        return _Section("scene", SceneReader(self.file).read([self._s_item(c) for c in children], pos), pos)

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
    """Add typed ``(name, type, pos, type_pos)`` items to ``target``; a repeated name is an error."""
    for name, type_name, pos, type_pos in items:
        if name in target:
            raise TampError(f"duplicate {kind} {name}", pos)
        target[name] = type_name
        positions[f"object {name}"] = pos
        positions[f"object type {name}"] = type_pos


def _unquote(raw: str) -> str:
    return re.sub(r"\\(.)", r"\1", raw[1:-1])

"""Lexical grounding: how strongly an instruction's own words point at each goal literal.

The goal decoder (:mod:`tamp.llm.planners.decoding`) scores literals with the language model; a
135M model on a domain it never saw often misses what the instruction plainly says ("Pick
up can1" decoded as ``bot-at(bed1)``). For every literal, this module reads the words the
domain itself uses for it and checks which of them the instruction says:

- the predicate's name and ``:text`` ("can-full", "{?c} is full");
- the skills that make it true, by name and ``:text`` ("fill-can", "switch on {?p}"); for
  ``not p``, the skills that make ``p`` false ("turn-off") and the predicate's words turned
  into their opposites ("open" -> "close", "on" -> "off": :data:`ANTONYMS`).

Words are compared by stem ("chopped" ~ "chop", "dried" ~ "dry"), a few English verbs of
one act share one stem (:data:`SYNONYMS`: "pick up" ~ "take", "shut" ~ "close"), and a
clause's words count fully for the literals about the objects that clause names, half for
the others. Words that name an argument's type, and the instruction's words that are part
of an object's name, do not count: they say which object, not which relation.

Objects are named by name, or described by an unchanging initial fact whose predicate the
instruction says ("the room with the window": ``has-window(roomb)``); one unchanging fact
away from those is *related* ("light up roomb": ``lamp-in(lamp2, roomb)``).

An object is also named by a word that only its name has and that is none of the domain's
own relation or skill words ("the fridge": ``sample-fridge``).

:meth:`Grounding.demands` reads the instruction as requests (parts at punctuation, "and",
"then"), each met by the literals that say its words about the objects it names; the
decoder charges a goal set for every request none of its atoms meets
(:func:`tamp.llm.planners.decoding.decode_goal_sets`, ``cover_cost``). A request of a quantified
type ("drill both parts") is one request per object of the type; one denied of everything
("nothing on bench2", "no wagon on siding_a") is one per fact it asks to undo. An object is
also named by where it is, when it alone of its type is there ("the wagon in the coal_yard").

:meth:`Grounding.prior` turns this into a cost in nats, ``weight`` times: the unsaid share
of the literal's best word set, 1 when it is about no named object (0.5 when about a related
one), 1 per argument that is a sibling of a named object (``can2`` when ``can1`` is named),
and 1 when it holds already (an instruction asks for a change).

Every word list comes from the domain (names, types, ``:text``) or is general English
(function words, :data:`SYNONYMS`, :data:`ANTONYMS`); nothing here names a domain. The lists
were written while the dev set's failures were read, so they are measured on the held-out
set apart (``benchmarks/llm_new_domains.py --sets heldout``, ``docs/llm-new-domains.md``).
"""

from __future__ import annotations

import re
from collections.abc import Iterable

from tamp.llm.planners.abbreviations import abbreviated, abbreviates, spelled_out
from tamp.llm.planners.parsing import is_negative, negative, positive
from tamp.llm.planners.verbalise import split_words

LEXICAL_WEIGHT = 3.0  # nats a literal pays when the instruction says none of its words
# particles tell "turn on" from "turn off" but say little alone: half a word
PARTICLES = frozenset("on off up down out away back over".split())
STOPWORDS = frozenset(
    "a an the to of at in into is are be been being was were it its it's and or then also too please could would will "
    "can may might must should shall you your me my i we us our they them their this that these those there here "
    "with for from by as so if when once after before while until done finished like want need mind love thanks "
    "thank some any all every each both either other another one ones what which whatever whichever who whom "
    "still already yet now right just only very much trouble sure make get let do does did has have had not no "
    "never without don't isn't than where how".split()
)
_WORD = re.compile(r"[a-z0-9][a-z0-9'_-]*")  # names may join words with _ or -
_NEGATION = frozenset("not no never without off".split())
_DENIAL = frozenset("not no never nothing none".split())  # a request asking for a false fact
# these deny it of every object ("nothing on bench2", "no wagon on the siding"): one demand per fact to undo
_NONE = frozenset("no nothing none".split())
# a request with these may deny only a part ("at the dock without the box") or keep the rest
# ("nothing else needs moving"): it demands nothing
_PARTIAL_DENIAL = frozenset(["without", "else"])


def stem(word: str) -> str:
    """A crude English stem: ``chopped`` -> ``chop``, ``dried`` -> ``dry``, ``served`` ->
    ``serv``, ``serve`` -> ``serv``, ``boxes`` -> ``box``."""
    w = word.lower()
    for suffix, keep in (("ies", "y"), ("ied", "y"), ("ing", ""), ("ed", ""), ("es", ""), ("s", "")):
        if w.endswith(suffix) and len(w) - len(suffix) >= (2 if keep else 3) and not (suffix == "s" and w.endswith("ss")):
            w = w[: -len(suffix)] + keep
            break
    if len(w) >= 4 and w[-1] == w[-2] and w[-1] not in "lsz":
        w = w[:-1]  # "chopp" -> "chop"
    return w[:-1] if len(w) >= 4 and w.endswith("e") else w


def _content(words: Iterable[str], drop: frozenset = frozenset()) -> dict[str, float]:
    """Stem -> weight of the content words among ``words`` (function words and ``drop`` out)."""
    out: dict[str, float] = {}
    for w in words:
        s = stem(w)
        if w in STOPWORDS or s in drop or not s.isalpha() or len(s) < 2:
            continue
        out[s] = max(out.get(s, 0.0), 0.5 if w in PARTICLES else 1.0)
    return out


def _type_stems(parameters, written=str) -> frozenset[str]:
    """The stems of the parameters' type names: they say which object, not which relation."""
    return frozenset(stem(w) for p in parameters for w in split_words(written(str(p.type or ""))))


def _template_words(text: str | None) -> list[str]:
    return [w for part in re.sub(r"\{[^{}]*\}", " ", text or "").lower().split() for w in split_words(part)]


# English verbs that robot instructions use for the same act: one stem stands for each group
# (general language, not any domain's: a domain's own words come from its names and :text)
SYNONYMS = (
    "go move walk head drive travel navigate",
    "take pick grab fetch collect lift",
    "put place set drop leave lay",
    "turn switch",
    "close shut",
    "bring carry deliver give hand",
)
_CANONICAL = {stem(w): group.split()[0] for group in SYNONYMS for w in group.split()}
# how English says a predicate false: "off" for lamp-on, "close" for door-open
ANTONYMS = (("on", "off"), ("open", "close"), ("full", "empty"), ("in", "out"), ("up", "down"), ("clean", "dirty"))
_OPPOSITE = {_CANONICAL.get(stem(a), stem(a)): _CANONICAL.get(stem(b), stem(b)) for pair in ANTONYMS
             for a, b in (pair, pair[::-1])}  # fmt: skip
_CLAUSE = re.compile(r"[,.;:!?]|\bthen\b")
# the parts of an instruction that each ask for something ("stamp book2 and book3, then shelve them")
_REQUEST = re.compile(r"[,.;:!?]|\b(?:then|and|afterwards)\b")
_PLACE = frozenset("in at on from inside near beside by".split())  # "the wagon in the coal_yard"
_QUANTIFIERS = frozenset("both all every each".split())  # "both parts": the request asks it of each part
_RESTRICTED = frozenset("of that which with whose not but except are is were was stand sit lie".split())
# words that open a description of an object by what holds of it now ("the car that's in a bay",
# "whatever's cooling on the rack"), and how many words after one the description may take
_RELATIVE = frozenset("that which who whatever whichever everything anything".split())
RELATIVE_SPAN = 5
# a part of the instruction saying one of these is also about what the last part naming anything
# named ("wash the coupe and get it dried"; "her" and "him" for boats and the like), or (plural)
# about everything named before ("wash the coupe and the SUV and dry them both")
_PRONOUNS = frozenset("it its itself her him".split())
_PLURAL = frozenset("them they their themselves".split())
_COUNT = re.compile(r"\d+|two|three|four|five|six|seven|eight|nine|ten")  # "all three sheets"
MEETS = 0.5  # the share of a literal's words a request must say for the literal to meet it


def _canonical(words: dict[str, float]) -> dict[str, float]:
    return {_CANONICAL.get(w, w): v for w, v in words.items()}


class Grounding:
    """For one problem: each literal's words and the instruction's; :meth:`prior` scores."""

    def __init__(self, problem, task, instruction: str, weight: float = LEXICAL_WEIGHT) -> None:
        from tamp.llm.planners.instruction import written_names

        objects = problem.all_objects()
        self.weight = weight
        self.objects = {o.lower(): t for o, t in objects.items()}
        self._typed = {stem(w): {o.lower() for o in problem.objects_of_type(t)} for t in problem.domain.types
                       for w in [t.lower()] if t != "object" and w.isalpha()}  # fmt: skip
        self._written = written = problem.written  # names as the files spell them: ``inCanister``
        text = self._text = spelled_out(written_names(instruction or "", objects, written), objects, written).lower()
        domain = problem.domain
        self._own = {p: self._own_words(domain, p) for p in {f[0] for f in task.facts} | set(domain.predicates)}
        self._relation_words = {w for sets in self._own.values() for words in sets for w in words}
        self._skills = {name.lower(): self._skill_words(sk) for name, sk in domain.skills.items()}
        self._short_words = {w for sets in (*self._own.values(), *self._skills.values()) for words in sets
                             for w in words if abbreviated(w)}  # fmt: skip
        self._parts, self._shared, self._short_parts = self._name_parts()
        self._facts_now = [tuple(x.lower() for x in (a.predicate, *a.args)) for a in problem.init]
        self.clauses = [(named, words) for named, words, _ in self._read_parts(_CLAUSE.split(text))]
        self.mentioned = set().union(*(m for m, _ in self.clauses)) if self.clauses else set()
        self.said = {w: v for _, words in self.clauses for w, v in words.items()}
        self.negated = bool(_NEGATION & set(_negations(text)))
        self._sources = self._by_fact(domain, task)
        # facts of predicates no skill changes: "the printed booklet" is no description where printing is a skill
        changing = {task.facts[i][0] for op in task.ops for i in (*op.add, *op.delete)}
        self.static = [f for f in self._facts_now if f[0] not in changing]
        self.named, self.related = self._described(self.mentioned, self.said)
        self._mentioned_types = {self.objects[o] for o in self.mentioned}
        self.initial = {f for i, f in enumerate(task.facts) if task.init >> i & 1}
        self.clauses = [(set().union(*self._described(named, words)), words) for named, words in self.clauses]

    def _name_parts(self) -> tuple[dict[str, str], dict[str, set[str]], dict[str, set[str]]]:
        """(word -> the one object whose name has it, stem of a word -> the several whose
        names have it, abbreviated part -> the objects whose names have it). The first:
        "fridge" -> ``sample-fridge``, for the words of object names that no other object's
        name has and that are none of the domain's own words for relations and skills ("stamp"
        stays a verb beside ``stamp-desk``) nor the name of a type of several objects ("wagon"
        beside ``box_wagon``). The second, of such words: "sheet" -> ``sheeta``, ``sheetb``.
        The third: ``bk`` -> ``{bk1}``, ``rpt`` -> ``{rpt1, rpt2}``
        (:mod:`tamp.llm.planners.abbreviations`)."""
        own = set(self._relation_words)
        own |= {w for sets in self._skills.values() for words in sets for w in words}
        own |= {w for w, objects in self._typed.items() if len(objects) > 1}  # "the wagon": any of the wagons
        owners: dict[str, set[str]] = {}
        short: dict[str, set[str]] = {}
        for name in self.objects:
            for w in split_words(self._written(name)):
                if w in STOPWORDS or _CANONICAL.get(stem(w), stem(w)) in own:
                    continue
                if len(w) >= 3 and w.isalpha():
                    owners.setdefault(w, set()).add(name)
                if abbreviated(w):
                    short.setdefault(w, set()).add(name)
        unique = {w: next(iter(names)) for w, names in owners.items() if len(names) == 1 and w not in self.objects}
        shared = {stem(w): names for w, names in owners.items() if len(names) > 1 and w not in self.objects}
        return unique, shared, short

    def _owner(self, token: str) -> str | None:
        """The one object a word names by a part of its name, said or abbreviated ("the
        booklet": ``bk1``)."""
        if token in self._parts:
            return self._parts[token]
        if token in STOPWORDS:
            return None
        cut = [self._parts[token[:n]] for n in (len(token) - 1, len(token) - 2) if n >= 3 and token[:n] in self._parts]
        if cut:  # a part that is the word cut short: ``mem1`` for "the memo"
            return cut[0]
        objects, is_type = self._abbreviation(token)
        return next(iter(objects)) if len(objects) == 1 and not is_type else None

    def _kind(self, token: str) -> set[str]:
        """The objects a word of a kind means: a type's ("parts", "printers" for type
        ``prt``), or those whose names share it ("sheets": ``sheetA``, ``sheetB``) or the
        abbreviated part it stands for ("reports": ``rpt1``, ``rpt2``)."""
        if token in STOPWORDS:
            return set()
        if stem(token) in self._typed:
            return self._typed[stem(token)]
        if stem(token) in self._shared:  # "the sheets": sheetA, sheetB, sheetC
            return self._shared[stem(token)]
        objects, is_type = self._abbreviation(token)
        return objects if is_type or len(objects) > 1 else set()

    def _abbreviation(self, token: str) -> tuple[set[str], bool]:
        """(the objects of the longest type name or name part abbreviating ``token``, whether
        it is a type's); none when two parts of that length do: "stock" is type ``stk``, not
        ``bnd-st``."""
        if token in STOPWORDS or not token.isalpha():
            return set(), False
        word = stem(token)
        found = [(len(part), objects, is_type)
                 for table, is_type in ((self._typed, True), (self._short_parts, False))
                 for part, objects in table.items() if abbreviates(part, token) or abbreviates(part, word)]  # fmt: skip
        if not found:
            return set(), False
        top = max(n for n, _, _ in found)
        best = [(objects, is_type) for n, objects, is_type in found if n == top]
        return best[0] if len(best) == 1 else (set(), False)

    def _read(self, text: str) -> tuple[set[str], dict[str, float]]:
        """(objects named, content words) of a piece of the instruction: an object is named
        by its name or by a word only its name has (:meth:`_name_parts`)."""
        tokens = _WORD.findall(text)
        owners = [None if t in self.objects else self._owner(t) for t in tokens]
        words = [w for t, o in zip(tokens, owners) if t not in self.objects and o is None for w in split_words(t)]
        named = {t for t in tokens if t in self.objects}
        for i, o in enumerate(owners):  # in a run of such words the first says which ("the soil sample")
            if o is not None and (i == 0 or owners[i - 1] is None):
                named.add(o)
        named |= self._placed(tokens) | self._relative(tokens)
        return named, self._content_words(words)

    def _content_words(self, words: list[str]) -> dict[str, float]:
        """The content words of ``words`` (stems, synonyms as one), with the domain's
        abbreviated words they spell out (:meth:`_with_short`)."""
        return self._with_short(words, _canonical(_content(words)))

    def _read_parts(self, parts: list[str]) -> list[tuple[set[str], dict[str, float], set[str]]]:
        """(objects named, content words, objects a pronoun refers to) of each part
        (:meth:`_read`): a part saying a pronoun also names what the last part naming
        anything named, or (:data:`_PLURAL`) everything the parts before it named."""
        reads = self._shared_tails(parts, [self._read(part) for part in parts])
        out, before, earlier = [], set(), set()
        for part, (named, words) in zip(parts, reads):
            tokens = set(_WORD.findall(part))
            referred = (earlier if _PLURAL & tokens else before if _PRONOUNS & tokens else set()) - named
            out.append((named | referred, words, referred))
            before = named | referred or before
            earlier = earlier | named
        return out

    def _shared_tails(self, parts: list[str], reads: list[tuple[set[str], dict[str, float]]]) -> list[tuple]:
        """``reads`` with a part that ends at an object taking what the next part says after
        its first object, when that is an object of the same type: "put bag7 and bag8 on
        cart-5" asks for bag7 on cart-5 too (and "A, B and C on D" for each, from the last)."""
        reads = list(reads)
        for i in range(len(parts) - 2, -1, -1):
            last = [t for t in _WORD.findall(parts[i]) if t not in STOPWORDS][-1:]
            first = [t for t in _WORD.findall(parts[i + 1]) if t not in STOPWORDS][:1]
            if not (last and first and last[0] in self.objects and first[0] in self.objects and last != first):
                continue
            (named, words), (after, rest) = reads[i], reads[i + 1]
            if self.objects[last[0]] == self.objects[first[0]] and named == {last[0]} and after - {first[0]}:
                reads[i] = (named | (after - {first[0]}), {**rest, **words})
        return reads

    def _with_short(self, words: list[str], content: dict[str, float]) -> dict[str, float]:
        """``content`` with the domain's abbreviated words that ``words`` spell out
        ("printed" says ``prtd``)."""
        if not self._short_words:
            return content
        for w in words:
            if w in STOPWORDS:
                continue
            s = stem(w)
            weight = content.get(_CANONICAL.get(s, s), 1.0)
            for short in self._short_words:
                if abbreviates(short, w) or abbreviates(short, s):
                    content[short] = max(content.get(short, 0.0), weight)
        return content

    def _placed(self, tokens: list[str]) -> set[str]:
        """Objects described by where they are: "the wagon waiting in the coal_yard" names the
        one wagon an initial fact puts with ``coal_yard`` (a type word, then within four words a
        place word and a named object); none when several are."""
        out = set()
        for i, t in enumerate(tokens):
            kind = self._kind(t)
            if not kind:
                continue
            for j in range(i + 1, min(i + 6, len(tokens) - 1)):
                if tokens[j] in _PLACE:
                    where = _after_place(tokens, j)
                    there = self._put_with(kind, where)
                    if where in self.objects and len(there) == 1:
                        out |= there
                    break
        return out

    def _put_with(self, kind: set[str], where: str | None) -> set[str]:
        """The objects of ``kind`` an initial fact puts with ``where`` ("the wagon in the coal_yard")."""
        return {o for f in self._facts_now if where in f[1:] for o in f[1:] if o in kind and o != where}

    def _relative(self, tokens: list[str]) -> set[str]:
        """Objects described by what holds of them now: a relative phrase whose words say an
        initial fact ("the car that's already in a bay": ``in-bay(car3, bay2)`` names ``car3``;
        "whatever's cooling on the rack"; "the car that isn't dirty": the cars of which no
        such fact holds), or a word before a kind word ("the muddy cars"). Of the fact's
        objects, those of the kind before the phrase when there is one, else those the phrase
        does not name; a phrase that names objects says only facts about them."""
        out: set[str] = set()
        for i, t in enumerate(tokens):
            if t.split("'")[0] in _RELATIVE:
                kind = self._kind(tokens[i - 1]) if i else set()
                span, undone = self._undone(tokens[i + 1 : i + 1 + RELATIVE_SPAN])
                denied = (t.endswith("n't") or "not" in _negations(" ".join(span[:2]))) != undone
            elif i and (kind := self._kind(t)) and self._adjective(tokens[i - 1]):
                span, denied = [tokens[i - 1]], False
            else:
                continue
            out |= self._holding(span, kind, denied)
        return out

    def _undone(self, span: list[str]) -> tuple[list[str], bool]:
        """``span`` with a word "un" makes of a relation's word said as that word, and whether
        one was: "the frame that's been uncapped" says ``capped`` denied."""
        for i, w in enumerate(span):
            if w.startswith("un") and len(w) > 4 and stem(w[2:]) in self._relation_words:
                return [*span[:i], w[2:], *span[i + 1 :]], True
        return span, False

    def _adjective(self, token: str) -> bool:
        """Whether ``token`` may describe the kind word after it: no function word, no kind,
        no object's name or part of one ("the blue van" names ``blue-van``)."""
        return (token not in STOPWORDS and token not in self.objects and not self._kind(token)
                and self._owner(token) is None)  # fmt: skip

    def _holding(self, span: list[str], kind: set[str], denied: bool) -> set[str]:
        """The objects a description ``span`` picks (:meth:`_relative`): those of the initial
        facts it says (of ``kind``, when given), or (``denied``) those of ``kind`` of which no
        fact of a predicate it says holds."""
        words = self._content_words(span)
        named = {o for w in span for o in ({w} if w in self.objects else self._kind(w))}
        parts = set(span)
        said = {f for f in self._facts_now if (not named or set(f[1:]) & named) and self._spans(f[0], words, parts)}
        if denied:
            return {o for o in kind if not any(o in f[1:] for f in said)} if kind and said else set()
        objects = {o for f in said for o in f[1:]}
        return objects & kind if kind else objects - named

    def _spans(self, predicate: str, words: dict[str, float], parts: set[str]) -> bool:
        """Whether a description says ``predicate``: all of one of its word sets, or, when it
        has no own words (``in-bay``: a function word and a type), every part of its name."""
        if any(self._own.get(predicate, ())):
            return self._says_all(predicate, words)
        return set(split_words(self._written(predicate))) <= parts | {"is", "has"}

    def _says_all(self, predicate: str, words: dict[str, float]) -> bool:
        """Whether ``words`` say all of one of ``predicate``'s own word sets."""
        return any(_fraction(w, words) >= 1.0 for w in self._own.get(predicate, ()))

    def _skill_words(self, skill) -> list[dict[str, float]]:
        drop = _type_stems(skill.parameters, self._written)
        return [_canonical(_content(split_words(self._written(skill.name)), drop)),
                _canonical(_content(_template_words(skill.text), drop))]  # fmt: skip

    def _own_words(self, domain, predicate: str) -> list[dict[str, float]]:
        decl = domain.predicates.get(predicate.lower())
        drop = _type_stems(decl.parameters if decl else (), self._written)
        own = [_canonical(_content(split_words(self._written(predicate)), drop))]
        if decl is not None and decl.text:
            own.append(_canonical(_content(_template_words(decl.text), drop)))
        return own

    def _by_fact(self, domain, task) -> dict[tuple, list[dict[str, float]]]:
        """Literal -> the word sets that name it (its predicate's, and its achievers')."""
        skills = self._skills
        makes: dict[int, set[str]] = {}
        breaks: dict[int, set[str]] = {}
        for op in task.ops:
            for i in op.add:
                makes.setdefault(i, set()).add(op.name.lower())
            for i in op.delete:
                breaks.setdefault(i, set()).add(op.name.lower())
        out: dict[tuple, list[dict[str, float]]] = {}
        for i, fact in enumerate(task.facts):
            own = self._own[fact[0]]
            out[fact] = own + [w for name in sorted(makes.get(i, ())) for w in skills.get(name, [])]
            negated = [w for name in sorted(breaks.get(i, ())) for w in skills.get(name, [])]
            opposite = [{_OPPOSITE[w]: v for w, v in words.items() if w in _OPPOSITE} for words in own]
            out[("not", *fact)] = negated + opposite + (own if self.negated else [])
        return out

    def _described(self, mentioned: set[str], said: dict[str, float]) -> tuple[set[str], set[str]]:
        """(objects named or described, objects related to those): an object is described
        by an unchanging initial fact whose predicate ``said`` says ("the room with the
        window": ``has-window(roomb)``), and related to a named one by an unchanging fact
        they share ("light up roomb": ``lamp-in(lamp2, roomb)``)."""
        named = set(mentioned)
        for fact in self.static:
            if self._says_all(fact[0], said):
                named |= set(fact[1:])
        related: set[str] = set()
        for fact in self.static:
            if set(fact[1:]) & named:
                related |= set(fact[1:]) - named
        return named, related

    def said_fraction(self, literal: tuple) -> float:
        """How much of the best word set naming ``literal`` the instruction says (0..1): in
        the clauses naming its objects, or half as much anywhere in the instruction."""
        args = {a.lower() for a in positive(literal)[1:]}
        local = [words for named, words in self.clauses if named & args]
        best = 0.0
        for words in self._sources.get(literal, ()):
            best = max(best, 0.5 * _fraction(words, self.said), *(_fraction(words, said) for said in local))
        return best

    def siblings_missed(self, literal: tuple) -> int:
        """Arguments of ``literal`` not named although an object of their type is."""
        return sum(1 for a in positive(literal)[1:] if a.lower() not in self.named and a.lower() not in self.related
                   and self.objects.get(a.lower()) in self._mentioned_types)  # fmt: skip

    def unnamed(self, literal: tuple) -> float:
        """0 when ``literal`` is about a named or described object, 0.5 about a related one,
        1 about neither (and 0 when the instruction names none)."""
        if not self.named:
            return 0.0
        args = {a.lower() for a in positive(literal)[1:]}
        return 0.0 if args & self.named else 0.5 if args & self.related else 1.0

    def prior(self, literal: tuple) -> float:
        """What decoding ``literal`` costs (<= 0): :attr:`weight` times the unsaid fraction of
        its words, plus its :meth:`unnamed` share, plus one per :meth:`siblings_missed`, plus
        one when it holds already (an instruction asks for a change; the model copies the
        listed relations: "Launder the black dress" decoded as ``in-hamper(black-dress)``,
        8 nats above ``laundered(black-dress)``)."""
        unsaid = 1.0 - self.said_fraction(literal) if self.said else 0.0
        held = 1.0 if literal in self.initial else 0.0
        return -self.weight * (unsaid + self.unnamed(literal) + self.siblings_missed(literal) + held)

    def priors(self, literals: Iterable[tuple]) -> dict[tuple, float]:
        return {a: self.prior(a) for a in literals}

    def demands(self, literals: Iterable[tuple]) -> list[frozenset]:
        """Per request of the instruction (its parts split at punctuation, "and", "then"),
        the ``literals`` that would meet it: they say at least :data:`MEETS` of its words and
        are about an object it names or describes, when it names any (about it in any way,
        when none says its words: "put it away in the fridge"). A part that names
        objects but says no word takes the words of the part before ("stamp book2 and book3":
        book3 is stamped too). A request of a quantified type demands it of each object, one
        denied of everything demands each fact undone (:meth:`_each`). Requests no literal
        meets are left out, and those with a word that may deny only a part of them or keep the
        rest ("without", "else")."""
        literals = list(literals)
        vocabulary = set(literals)
        out, before = [], {}
        parts = _REQUEST.split(self._text)
        for part, (named, words, referred) in zip(parts, self._read_parts(parts)):
            words = words or (before if named else {})
            before = words
            if not words or _PARTIAL_DENIAL & set(_WORD.findall(part)):
                continue
            about = self._described(named, words)[0] if named else set()
            meets = self._meeting(literals, words, about, bool(_DENIAL & set(_negations(part))))
            for each in self._each(part, meets, words, vocabulary, referred) if meets else ():
                if each not in out:
                    out.append(each)
        return out

    def _each(self, part: str, meets: frozenset, words: dict[str, float], vocabulary: set,
              referred: set[str] = frozenset()) -> list[frozenset]:  # fmt: skip
        """A request's demands: one per fact it denies of everything ("nothing on bench2":
        each ``not on(x, bench2)``); one per object of a type it quantifies ("drill both
        parts", "every lamp") or of those its pronoun refers to ("dry them both"), the literals
        of ``meets`` about that object, for the objects of which none holds yet (a can already
        at the shed asks for nothing; after "from", less those that hold); else ``meets``."""
        tokens = _WORD.findall(part)
        if _NONE & set(tokens):
            return [frozenset([a]) for a in self._denied(tokens, meets, words, vocabulary)]
        typed = self._quantified(tokens, _QUANTIFIERS)
        if not typed and referred and _QUANTIFIERS & set(tokens):  # "dry them both"
            typed = [set(referred)]
        if not typed:
            return [meets]
        each = [frozenset(a for a in meets if o in {x.lower() for x in positive(a)[1:]})
                for o in sorted(set().union(*typed))]  # fmt: skip
        if "from" in tokens:  # "move both frames from the east hive": what holds now is where they start
            each = [frozenset(a for a in d if not self._holds(a)) for d in each]
        return [d for d in each if d and not any(self._holds(a) for a in d)] or [meets]

    def _quantified(self, tokens: list[str], quantifiers: frozenset) -> list[set[str]]:
        """The objects of each type a word of ``quantifiers`` comes before ("both parts", "all
        three sheets"), unless a restriction or a description follows ("every box of a primary
        colour", "both boxes are too far"); of them, those an initial fact puts with the place
        a place word names next ("both frames from the east hive")."""
        out = []
        for i, q in enumerate(tokens):
            at = i + 2 if tokens[i + 1 : i + 2] and _COUNT.fullmatch(tokens[i + 1]) else i + 1
            if q not in quantifiers or at >= len(tokens) or not (kind := self._kind(tokens[at])):
                continue
            nxt = tokens[at + 1] if at + 1 < len(tokens) else ""
            if nxt in _RESTRICTED:
                continue
            out.append((self._put_with(kind, _after_place(tokens, at + 1)) or kind) if nxt in _PLACE else kind)
        return out

    def _denied(self, tokens: list[str], meets: frozenset, words: dict[str, float], vocabulary: set) -> list[tuple]:
        """The negations (in ``vocabulary``) of the facts holding now that a request denies of
        everything: those among ``meets`` about the type it names ("no wagon"), else those
        that say its words ("nothing on bench2")."""
        typed = self._quantified(tokens, _NONE)
        facts = sorted({positive(a) for a in meets if positive(a) in self.initial})
        return [negative(f) for f in facts if negative(f) in vocabulary
                and (len(f) > 1 and f[1].lower() in typed[0] if typed else self._says(f, words))]  # fmt: skip

    def _says(self, literal: tuple, words: dict[str, float]) -> bool:
        """Whether ``words`` say at least :data:`MEETS` of one of ``literal``'s word sets."""
        return any(_fraction(w, words) >= MEETS for w in self._sources.get(literal, ()))

    def _holds(self, literal: tuple) -> bool:
        """Whether ``literal`` holds in the initial state."""
        return (positive(literal) not in self.initial) if is_negative(literal) else literal in self.initial

    def _meeting(self, literals: list, words: dict[str, float], about: set[str], negated: bool) -> frozenset:
        """The literals that meet a request: those saying its words, of them the ones about
        the most of its objects (when it names any); when none says its words, those about
        the most of its objects ("put it away in the fridge"). Only negative ones when the
        request is negated ("isn't holding anything") and any is left."""
        said = [a for a in literals if self._says(a, words)]
        if about:
            cover = {a: len({x.lower() for x in positive(a)[1:]} & about) for a in literals}
            pool = [a for a in said if cover[a]] or literals
            most = max((cover[a] for a in pool), default=0)
            said = [a for a in pool if most and cover[a] == most]
        if negated:
            said = [a for a in said if is_negative(a)] or said
        return frozenset(said)


def _after_place(tokens: list[str], at: int) -> str | None:
    """The word a place word at ``at`` names ("in the coal_yard": ``coal_yard``), one "the" skipped."""
    j = at + 2 if tokens[at + 1 : at + 2] == ["the"] else at + 1
    return tokens[j] if j < len(tokens) else None


def _negations(text: str) -> list[str]:
    """The words of ``text``, with "isn't"-style contractions read as "not"."""
    return ["not" if w.endswith("n't") else w for w in _WORD.findall(text)]


def _fraction(words: dict[str, float], said: dict[str, float]) -> float:
    """The weight of ``words`` that ``said`` holds, over the lesser of their weight and two words."""
    total = sum(words.values())
    if not total:
        return 0.0
    return min(1.0, sum(v for w, v in words.items() if w in said) / min(total, 2.0))


__all__ = ["Grounding", "LEXICAL_WEIGHT", "stem"]

"""The files a ``tamp`` command names: ``[DOMAIN] PROBLEM ...``, the domain found beside
the problem when it is left out (as ``check`` and ``compare`` find it)."""

from __future__ import annotations

import re
from pathlib import Path

from tamp.errors import TampError
from tamp.lang.loader import load_domain, read_source
from tamp.model import Domain

PROBLEM_DOMAIN = re.compile(r"\(\s*:domain\s+([^\s()]+)", re.IGNORECASE)


def domain_file(problem: str, wanted: str | None) -> tuple[Path, Domain]:
    """(file, domain) of the domain named ``wanted`` (any, when None) in a domain*.pddl
    beside ``problem`` or one folder up (``DOMAIN_DIR/problems/p.pddl``), as compare finds it."""
    here = Path(problem).parent
    for candidate in [*sorted(here.glob("*domain*.pddl")), *sorted(here.parent.glob("*domain*.pddl"))]:
        try:
            domain = load_domain(candidate)
        except TampError:
            continue  # not this problem's domain, or broken: it gets its own report when checked
        if wanted is None or domain.name == wanted:
            return candidate, domain
    raise TampError(f"no domain file found for this problem (it names domain {wanted}); pass the domain file "
                    f"before it", file=problem)  # fmt: skip


def positional_files(args, names: tuple[str, ...]) -> None:
    """Sets ``args.domain`` and each of ``names`` from ``args.files``: the domain is optional
    (the first of one more file than ``names``), else found beside the problem (:func:`domain_file`)."""
    if len(args.files) not in (len(names), len(names) + 1):
        raise TampError(f"expected [DOMAIN] {' '.join(n.upper() for n in names)}, not {len(args.files)} files")
    given = args.files[-len(names):]
    for attr, value in zip(names, given):
        setattr(args, attr, value)
    if len(args.files) > len(names):
        args.domain = args.files[0]
        return
    match = PROBLEM_DOMAIN.search(read_source(Path(given[0]))[0])
    args.domain = str(domain_file(given[0], match.group(1).lower() if match else None)[0])

"""Cassandra's ``.pomdp`` file format (the one pomdp-solve reads): import and export.

Import (:func:`parse_pomdp`, :func:`read_pomdp`) accepts the whole format:

- preamble, in any order: ``discount: %f``, ``values: reward|cost`` (``cost``
  negates every reward; default ``reward``), ``states:``, ``actions:``,
  ``observations:`` each as a count or as a list of names (the format's names
  are a letter, then letters, digits, ``_`` or ``-``; this reader also takes
  other characters after the first letter, except ``:``, ``*`` and ``#``);
  later entries may refer to an element by name or by its 0-based index;
- an optional start belief: ``start:`` followed by a vector of S
  probabilities, ``uniform``, or one state (name or index);
  ``start include: s ...`` (uniform over the listed states) or
  ``start exclude: s ...`` (uniform over the others).  Without one the start
  belief is uniform;
- ``T:``, ``O:`` and ``R:`` entries, with ``*`` allowed in every position:
  ``T: a : s : s2 p``, ``T: a : s`` + a row of S values or ``uniform``,
  ``T: a`` + an S×S matrix or ``uniform`` or ``identity``;
  ``O: a : s2 : o p``, ``O: a : s2`` + a row of O values or ``uniform``,
  ``O: a`` + an S×O matrix or ``uniform`` (or ``identity`` when S = O);
  ``R: a : s : s2 : o r``, ``R: a : s : s2`` + a row of O values,
  ``R: a : s`` + an S×O matrix.  A later entry overwrites an earlier one;
  unspecified probabilities and rewards are 0;
- comments from ``#`` to the end of the line, anywhere.

The record keeps the expected immediate reward
``reward[a, s] = sum_{s2, o} T[a, s, s2] O[a, s2, o] R(a, s, s2, o)``; where
``R(a, s, ., .)`` is one constant (the common case) that constant is kept as
written, without the summation.  Probabilities are kept exactly as written
(no renormalisation); each distribution must sum to 1 within
:data:`planning.checks.SUM_TOLERANCE`.  States that are absorbing
(``T[a, s, s] == 1``) with zero reward under every action are marked
``terminal``.  An invalid file raises
:class:`~planning.errors.PlanningInputError` naming the file, the line and
what was expected.

Export (:func:`format_pomdp`, :func:`write_pomdp`) writes every number with
``repr`` precision, so export → import gives bit-identical arrays and the same
:meth:`~planning.model.POMDP.digest`.  Names that are not valid ``.pomdp``
identifiers (the clothes model's ``move R->L wrinkle shallow/config-3``) are
written as sanitised identifiers, and the exact names are kept in a comment
``# clothsep-names actions [...]`` (JSON) that this importer reads back when
it still matches the identifiers; other readers ignore it.
"""

from __future__ import annotations

import json
import os
import re
from collections.abc import Sequence
from pathlib import Path
from typing import NamedTuple

import numpy as np

from planning.checks import check_model, terminal_states
from planning.errors import PlanningInputError
from planning.files import write_text_atomic
from planning.model import POMDP, FloatArray

__all__ = ["format_pomdp", "parse_pomdp", "read_pomdp", "write_pomdp"]

_SECTIONS = ("discount", "values", "states", "actions", "observations", "start")
_RESERVED = frozenset(
    {*_SECTIONS, "include", "exclude", "uniform", "identity", "reward", "cost", "T", "O", "R"}
)
_IDENTIFIER = re.compile(r"[A-Za-z][A-Za-z0-9_\-]*\Z")
_TOKEN = re.compile(
    r"(?P<colon>:)|(?P<star>\*)"
    r"|(?P<number>[+-]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][+-]?\d+)?)"
    r"|(?P<name>[A-Za-z][^\s:*]*)|(?P<other>[^\s:*]+)"
)
_NAMES_COMMENT = re.compile(r"\s*#\s*clothsep-names\s+(states|actions|observations)\s+(.*)$")


class _Token(NamedTuple):
    kind: str  # "colon" | "star" | "number" | "name" | "other"
    text: str
    line: int


def _tokenize(text: str) -> tuple[list[_Token], dict[str, list[str]]]:
    tokens: list[_Token] = []
    names: dict[str, list[str]] = {}
    for lineno, raw in enumerate(text.splitlines(), start=1):
        hint = _NAMES_COMMENT.match(raw)
        if hint is not None:
            try:
                value = json.loads(hint.group(2))
            except ValueError:
                value = None
            if isinstance(value, list) and all(isinstance(v, str) for v in value):
                names[hint.group(1)] = value
        line = raw.split("#", 1)[0]
        tokens.extend(
            _Token(m.lastgroup or "other", m.group(), lineno) for m in _TOKEN.finditer(line)
        )
    return tokens, names


def _is_int(token: _Token) -> bool:
    return token.kind == "number" and token.text.lstrip("+").isdigit()


class _Parser:
    """Recursive-descent reader over the token list; fills dense arrays."""

    def __init__(self, text: str, source: str) -> None:
        self.source = source
        self.tokens, self.name_hints = _tokenize(text)
        self.pos = 0
        self.discount: float | None = None
        self.discount_line = 0
        self.cost = False
        self.names: dict[str, list[str]] = {}
        self.start: FloatArray | None = None
        self.t: FloatArray | None = None
        self.o: FloatArray | None = None
        self.r_const: FloatArray | None = None
        self.r_dense: dict[tuple[int, int], FloatArray] = {}

    # -- token helpers -------------------------------------------------
    def error(self, expected: str, token: _Token | None = None) -> PlanningInputError:
        if token is None:
            token = self.peek()
        if token is None:
            last = self.tokens[-1].line if self.tokens else 1
            return PlanningInputError(
                f"{self.source}: line {last}: expected {expected}, found end of file"
            )
        return PlanningInputError(
            f"{self.source}: line {token.line}: expected {expected}, found {token.text!r}"
        )

    def peek(self, ahead: int = 0) -> _Token | None:
        i = self.pos + ahead
        return self.tokens[i] if i < len(self.tokens) else None

    def take(self) -> _Token:
        token = self.peek()
        if token is None:
            raise self.error("more input")
        self.pos += 1
        return token

    def expect_colon(self, after: str) -> None:
        token = self.peek()
        if token is None or token.kind != "colon":
            raise self.error(f"':' after {after!r}")
        self.pos += 1

    def at_section_start(self) -> bool:
        token = self.peek()
        if token is None:
            return True
        if token.kind != "name":
            return False
        if token.text in _SECTIONS:
            return True
        nxt = self.peek(1)
        return token.text in ("T", "O", "R") and nxt is not None and nxt.kind == "colon"

    def numbers(self) -> tuple[list[float], int]:
        """Consecutive number tokens (possibly none) and the line of the first."""
        first = self.peek()
        line = first.line if first is not None else 0
        values: list[float] = []
        while (token := self.peek()) is not None and token.kind == "number":
            values.append(float(token.text))
            self.pos += 1
        return values, line

    # -- preamble ------------------------------------------------------
    def parse(self) -> POMDP:
        while (token := self.peek()) is not None:
            if token.kind == "name" and token.text in _SECTIONS:
                self.pos += 1
                getattr(self, f"section_{token.text}")(token)
            elif token.kind == "name" and token.text in ("T", "O", "R"):
                self.pos += 1
                self.expect_colon(token.text)
                self.require_preamble(token)
                {"T": self.entry_t, "O": self.entry_o, "R": self.entry_r}[token.text]()
            else:
                raise self.error(
                    "a preamble line (discount:, values:, states:, actions:, "
                    "observations:), start:, or a T:, O: or R: entry"
                )
        return self.finish()

    def section_discount(self, keyword: _Token) -> None:
        self.expect_colon("discount")
        token = self.take()
        if token.kind != "number":
            raise self.error("a number for the discount", token)
        self.discount = float(token.text)
        self.discount_line = token.line

    def section_values(self, keyword: _Token) -> None:
        self.expect_colon("values")
        token = self.take()
        if token.text not in ("reward", "cost"):
            raise self.error("'reward' or 'cost'", token)
        self.cost = token.text == "cost"

    def _element_list(self, kind: str) -> None:
        if kind in self.names:
            raise self.error(f"{kind} to be declared once", self.tokens[self.pos - 1])
        if self.t is not None:
            raise self.error(f"{kind}: before the first T:, O: or R: entry")
        self.expect_colon(kind)
        first = self.peek()
        if first is not None and _is_int(first):
            self.pos += 1
            count = int(first.text)
            if count < 1:
                raise self.error(f"a positive number of {kind}", first)
            self.names[kind] = [str(i) for i in range(count)]
            return
        names: list[str] = []
        while not self.at_section_start():
            token = self.take()
            if token.kind != "name":
                raise self.error(f"a count or names of {kind}", token)
            if token.text in _RESERVED:
                raise self.error(f"a name of one of the {kind} (not a keyword)", token)
            if token.text in names:
                raise self.error(f"distinct names of {kind}", token)
            names.append(token.text)
        if not names:
            raise self.error(f"a count or names of {kind}")
        hint = self.name_hints.get(kind)
        if hint is not None and _identifiers(hint, kind[0]) == names:
            names = list(hint)
        self.names[kind] = names

    def section_states(self, keyword: _Token) -> None:
        self._element_list("states")

    def section_actions(self, keyword: _Token) -> None:
        self._element_list("actions")

    def section_observations(self, keyword: _Token) -> None:
        self._element_list("observations")

    def section_start(self, keyword: _Token) -> None:
        if "states" not in self.names:
            raise self.error("states: before start:", keyword)
        n = len(self.names["states"])
        mode = self.peek()
        if mode is not None and mode.kind == "name" and mode.text in ("include", "exclude"):
            self.pos += 1
            self.expect_colon(f"start {mode.text}")
            chosen = np.zeros(n, dtype=bool)
            count = 0
            while not self.at_section_start():
                chosen[self.element("states")] = True
                count += 1
            if count == 0:
                raise self.error(f"states to {mode.text}")
            if mode.text == "exclude":
                chosen = ~chosen
            if not chosen.any():
                raise self.error("start exclude: to leave at least one state", mode)
            self.start = chosen / chosen.sum()
            return
        self.expect_colon("start")
        token = self.peek()
        if token is not None and token.kind == "name" and token.text == "uniform":
            self.pos += 1
            self.start = np.full(n, 1.0 / n)
            return
        if token is not None and (token.kind == "name" or (_is_int(token) and n > 1)):
            nxt = self.peek(1)
            single = token.kind == "name" or nxt is None or nxt.kind != "number"
            if single:
                index = self.element("states")
                if isinstance(index, slice):
                    raise self.error("one state, 'uniform' or S probabilities", token)
                self.start = np.zeros(n)
                self.start[index] = 1.0
                return
        values, line = self.numbers()
        if len(values) != n:
            raise PlanningInputError(
                f"{self.source}: line {line or keyword.line}: start: expected {n} "
                f"probabilities (one per state), found {len(values)}"
            )
        self.start = np.array(values, dtype=np.float64)

    def require_preamble(self, keyword: _Token) -> None:
        if self.t is not None:
            return
        missing = [k for k in ("states", "actions", "observations") if k not in self.names]
        if missing:
            raise self.error(f"{', '.join(missing)}: declared before the first entry", keyword)
        n_s, n_a, n_o = (len(self.names[k]) for k in ("states", "actions", "observations"))
        self.t = np.zeros((n_a, n_s, n_s))
        self.o = np.zeros((n_a, n_s, n_o))
        self.r_const = np.zeros((n_a, n_s))

    # -- entries -------------------------------------------------------
    def element(self, kind: str) -> int | slice:
        """One state/action/observation reference: name, index or ``*``."""
        token = self.take()
        names = self.names[kind]
        if token.kind == "star":
            return slice(None)
        if _is_int(token):
            index = int(token.text)
            if index >= len(names):
                raise self.error(f"an index of {kind} below {len(names)}", token)
            return index
        if token.kind == "name":
            try:
                return names.index(token.text)
            except ValueError:
                pass
        raise self.error(f"one of the {kind} (name, index or '*')", token)

    def has_colon(self) -> bool:
        token = self.peek()
        if token is not None and token.kind == "colon":
            self.pos += 1
            return True
        return False

    def keyword(self, *allowed: str) -> str | None:
        token = self.peek()
        if token is not None and token.kind == "name" and token.text in allowed:
            self.pos += 1
            return token.text
        return None

    def block(self, shape: tuple[int, ...], what: str, allowed: tuple[str, ...]) -> FloatArray:
        """A row/matrix of numbers of ``shape``, or one of the ``allowed`` keywords."""
        first = self.peek()
        word = self.keyword(*allowed)
        if word == "uniform":
            return np.full(shape, 1.0 / shape[-1])
        if word == "identity":
            return np.eye(shape[0], shape[1])
        values, line = self.numbers()
        size = int(np.prod(shape))
        if len(values) != size:
            if not values:
                options = " or ".join([f"{size} numbers", *(repr(a) for a in allowed)])
                raise self.error(f"{what}: {options}", first)
            raise PlanningInputError(
                f"{self.source}: line {line}: {what}: expected {size} numbers, found {len(values)}"
            )
        return np.array(values, dtype=np.float64).reshape(shape)

    def single(self, what: str) -> float:
        token = self.take()
        if token.kind != "number":
            raise self.error(f"a number for {what}", token)
        nxt = self.peek()
        if nxt is not None and nxt.kind == "number":
            raise self.error(f"one number for {what}", nxt)
        return float(token.text)

    def entry_t(self) -> None:
        assert self.t is not None
        n_s = self.t.shape[1]
        a = self.element("actions")
        if not self.has_colon():
            self.t[a] = self.block((n_s, n_s), "T matrix", ("uniform", "identity"))
            return
        s = self.element("states")
        if not self.has_colon():
            self.t[a, s] = self.block((n_s,), "T row", ("uniform",))
            return
        s2 = self.element("states")
        self.t[a, s, s2] = self.single("T: probability")

    def entry_o(self) -> None:
        assert self.o is not None
        n_s, n_o = self.o.shape[1:]
        a = self.element("actions")
        if not self.has_colon():
            allowed = ("uniform", "identity") if n_s == n_o else ("uniform",)
            self.o[a] = self.block((n_s, n_o), "O matrix", allowed)
            return
        s2 = self.element("states")
        if not self.has_colon():
            self.o[a, s2] = self.block((n_o,), "O row", ("uniform",))
            return
        o = self.element("observations")
        self.o[a, s2, o] = self.single("O: probability")

    def entry_r(self) -> None:
        assert self.r_const is not None
        n_s = self.r_const.shape[1]
        n_o = len(self.names["observations"])
        a = self.element("actions")
        self.expect_colon("R: action")
        s = self.element("states")
        if not self.has_colon():
            self.set_reward(a, s, slice(None), slice(None), self.block((n_s, n_o), "R matrix", ()))
            return
        s2 = self.element("states")
        if not self.has_colon():
            self.set_reward(a, s, s2, slice(None), self.block((n_o,), "R row", ()))
            return
        o = self.element("observations")
        self.set_reward(a, s, s2, o, self.single("R: value"))

    def set_reward(
        self,
        a: int | slice,
        s: int | slice,
        s2: int | slice,
        o: int | slice,
        value: FloatArray | float,
    ) -> None:
        assert self.r_const is not None
        n_a, n_s = self.r_const.shape
        n_o = len(self.names["observations"])
        whole = s2 == slice(None) and o == slice(None) and np.ndim(value) == 0
        for ai in range(n_a)[a] if isinstance(a, slice) else [a]:
            for si in range(n_s)[s] if isinstance(s, slice) else [s]:
                if whole:
                    self.r_const[ai, si] = value
                    self.r_dense.pop((ai, si), None)
                    continue
                dense = self.r_dense.get((ai, si))
                if dense is None:
                    dense = np.full((n_s, n_o), self.r_const[ai, si])
                    self.r_dense[(ai, si)] = dense
                dense[s2, o] = value

    # -- assembly ------------------------------------------------------
    def finish(self) -> POMDP:
        if self.discount is None:
            raise PlanningInputError(f"{self.source}: discount: expected 'discount: %f', missing")
        if not 0.0 < self.discount < 1.0:
            raise PlanningInputError(
                f"{self.source}: line {self.discount_line}: discount: expected a number "
                f"in (0, 1), found {self.discount!r}"
            )
        if self.t is None or self.o is None or self.r_const is None:
            missing = [k for k in ("states", "actions", "observations") if k not in self.names]
            if missing:
                raise PlanningInputError(
                    f"{self.source}: {missing[0]}: expected a declaration, missing"
                )
            raise PlanningInputError(f"{self.source}: T: expected T: and O: entries, missing")
        reward = self.r_const.copy()
        for (a, s), dense in self.r_dense.items():
            reward[a, s] = float(self.t[a, s] @ (self.o[a] * dense).sum(axis=1))
        if self.cost:
            reward = -reward
        n_s = self.t.shape[1]
        start = self.start if self.start is not None else np.full(n_s, 1.0 / n_s)
        model = POMDP(
            states=tuple(self.names["states"]),
            actions=tuple(self.names["actions"]),
            observations=tuple(self.names["observations"]),
            transition=self.t,
            observation=self.o,
            reward=reward,
            discount=self.discount,
            initial_belief=start,
            terminal=np.zeros(0, dtype=bool),
            provenance=f"imported from {self.source}",
        )
        check_model(model, source=self.source)
        terminal = terminal_states(model)
        if terminal.any():
            model = POMDP(
                states=model.states,
                actions=model.actions,
                observations=model.observations,
                transition=model.transition,
                observation=model.observation,
                reward=model.reward,
                discount=model.discount,
                initial_belief=model.initial_belief,
                terminal=terminal,
                provenance=model.provenance,
            )
        return model


def parse_pomdp(text: str, source: str = "<string>") -> POMDP:
    """Read a model from ``.pomdp`` text; ``source`` names it in error messages."""
    return _Parser(text, source).parse()


def read_pomdp(path: str | os.PathLike[str]) -> POMDP:
    """Read a ``.pomdp`` file."""
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as error:
        raise PlanningInputError(
            f"{path}: expected a readable .pomdp text file ({error})"
        ) from None
    return parse_pomdp(text, source=str(path))


# ---------------------------------------------------------------------------
# export


def _identifiers(names: Sequence[str], prefix: str) -> list[str]:
    """Valid, distinct ``.pomdp`` identifiers for ``names`` (unchanged when already valid)."""
    result: list[str] = []
    used: set[str] = set()
    for name in names:
        ident = name
        if not _IDENTIFIER.match(ident) or ident in _RESERVED:
            ident = name.replace("->", "-to-")
            ident = re.sub(r"[^A-Za-z0-9_\-]+", "_", ident).strip("_")
            if not ident or not ident[0].isalpha() or ident in _RESERVED:
                ident = f"{prefix}_{ident}" if ident else prefix
        base, k = ident, 2
        while ident in used:
            ident = f"{base}_{k}"
            k += 1
        used.add(ident)
        result.append(ident)
    return result


def _fmt(x: float) -> str:
    """Shortest text that reads back as the same float64, always with a decimal point."""
    text = repr(float(x))
    if "e" in text and "." not in text:
        mantissa, exponent = text.split("e")
        text = f"{mantissa}.0e{exponent}"
    if text in ("inf", "-inf", "nan"):
        raise ValueError(f"cannot write a non-finite number ({text}) to .pomdp")
    return text


def _declaration(kind: str, names: Sequence[str]) -> list[str]:
    if list(names) == [str(i) for i in range(len(names))]:
        return [f"{kind}: {len(names)}"]
    idents = _identifiers(names, kind[0])
    lines = []
    if idents != list(names):
        lines.append(f"# clothsep-names {kind} {json.dumps(list(names))}")
    lines.append(f"{kind}: {' '.join(idents)}")
    return lines


def _rows(tag: str, array: FloatArray) -> list[str]:
    """``T:``/``O:`` entries for an (A, S, N) array: dense rows, or sparse for sparse rows."""
    lines: list[str] = []
    for a in range(array.shape[0]):
        for s in range(array.shape[1]):
            row = array[a, s]
            nonzero = np.flatnonzero(row)
            if 3 * len(nonzero) < len(row):
                lines.extend(f"{tag}: {a} : {s} : {j} {_fmt(row[j])}" for j in nonzero)
            else:
                lines.append(f"{tag}: {a} : {s}")
                lines.append(" ".join(_fmt(v) for v in row))
    return lines


def format_pomdp(model: POMDP) -> str:
    """The model as ``.pomdp`` text (``values: reward``, every number exact)."""
    lines = ["# Written by clothsep (planning.cassandra.format_pomdp)."]
    lines += [f"# {line}" for line in model.provenance.splitlines()]
    lines += [f"discount: {_fmt(model.discount)}", "values: reward"]
    lines += _declaration("states", model.states)
    lines += _declaration("actions", model.actions)
    lines += _declaration("observations", model.observations)
    lines += ["", "start:", " ".join(_fmt(p) for p in model.initial_belief), ""]
    lines += _rows("T", np.asarray(model.transition))
    lines.append("")
    lines += _rows("O", np.asarray(model.observation))
    lines.append("")
    for a in range(model.n_actions):
        row = np.asarray(model.reward[a])
        written = (row != 0.0) | np.signbit(row)  # -0.0 is written too: bit-exact
        if np.all(row == row[0]) and np.all(np.signbit(row) == np.signbit(row[0])):
            if written[0]:
                lines.append(f"R: {a} : * : * : * {_fmt(row[0])}")
            continue
        lines.extend(f"R: {a} : {s} : * : * {_fmt(row[s])}" for s in np.flatnonzero(written))
    lines.append("")
    return "\n".join(lines)


def write_pomdp(model: POMDP, path: str | os.PathLike[str]) -> None:
    """Write ``format_pomdp(model)`` to ``path`` atomically (temp file + rename).

    Raises:
        PlanningInputError: if ``path`` cannot be written (nothing is left behind).
    """
    text = format_pomdp(model)
    try:
        write_text_atomic(path, text)
    except OSError as error:
        raise PlanningInputError(f"{path}: expected a writable location ({error})") from None

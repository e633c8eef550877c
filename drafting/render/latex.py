"""The project's label strings as LaTeX text, for the TikZ and beamer backends.

A plate's texts are written for the stroke lettering (:mod:`drafting.sheet.lettering`): primes ′ ″ ‴,
Unicode sub- and superscripts (``P₁``, ``5ₛ``), the underscore forms ``h_ρ``, ``x_{12}``, Greek
letters, a few signs (° · − ∠ ×). :func:`latex` turns such a text into LaTeX that the document's
own fonts set: the symbols of a geometry (points, lines, planes, angles, numbers) in math mode,
words in text mode::

    P₁′            $P_{1}'$
    Γ1             $\\Gamma_{1}$         (a Greek letter and its digits: the paper's Γ₁)
    h_ρ            $h_{\\rho}$
    x′_B′          $x'_{B'}$
    α (with H)     $\\alpha$ (with $H$)
    A₂ = B₂        $A_{2} = B_{2}$
    Monge, Géométrie descriptive (1799), § 27
                   Monge, G\\'eom\\'etrie descriptive $(1799),$ $\\S$ $27$

A word (a run without spaces) is text when it holds two lower-case Latin letters in a row
("with", "cm", "eqs.") or a dash – —, or is the article "a"; otherwise it is math, and
neighbouring math words are set in one formula (so ``c = 20`` spaces as a formula does). The
output is ASCII (accents as ``\\'e``), needs no package beyond LaTeX's own, and depends only on the
text. A character with no LaTeX spelling here is written as itself (UTF-8: LaTeX's default input).
"""

from __future__ import annotations

import re
import unicodedata
from functools import lru_cache

from drafting.sheet import lettering

__all__ = ["latex"]

_GREEK = {
    "α": "alpha", "β": "beta", "γ": "gamma", "δ": "delta", "ε": "varepsilon", "ζ": "zeta",
    "η": "eta", "θ": "theta", "ι": "iota", "κ": "kappa", "λ": "lambda", "μ": "mu", "ν": "nu",
    "ξ": "xi", "π": "pi", "ρ": "rho", "σ": "sigma", "ς": "varsigma", "τ": "tau", "υ": "upsilon",
    "φ": "varphi", "ϕ": "phi", "χ": "chi", "ψ": "psi", "ω": "omega", "ϑ": "vartheta",
    "Γ": "Gamma", "Δ": "Delta", "Θ": "Theta", "Λ": "Lambda", "Ξ": "Xi", "Π": "Pi", "Σ": "Sigma",
    "Υ": "Upsilon", "Φ": "Phi", "Ψ": "Psi", "Ω": "Omega",
}  # fmt: skip
_GREEK_CAPS_LATIN = {"Α": "A", "Β": "B", "Ε": "E", "Ζ": "Z", "Η": "H", "Ι": "I", "Κ": "K", "Μ": "M"}
#: signs in math mode
_MATH = {
    "′": "'", "″": "''", "‴": "'''", "−": "-", "-": "-", "°": "^{\\circ}", "·": "\\cdot ",
    "∠": "\\angle ", "×": "\\times ", "±": "\\pm ", "≤": "\\le ", "≥": "\\ge ", "≠": "\\ne ",
    "≈": "\\approx ", "∞": "\\infty ", "∥": "\\parallel ", "⊥": "\\perp ", "→": "\\to ",
    "∩": "\\cap ", "∪": "\\cup ", "⊂": "\\subset ", "⊃": "\\supset ", "∃": "\\exists ",
    "{": "\\{", "}": "\\}", "%": "\\%", "&": "\\&", "#": "\\#", "$": "\\$", "_": "\\_",
    "^": "\\hat{}", "~": "\\sim ", "\\": "\\backslash ", "§": "\\S ", "'": "'", "|": "|",
    "½": "\\frac12", "–": "\\text{--}", "√": "\\surd ", "∑": "\\sum ", "∫": "\\int ",
    "∈": "\\in ", "∉": "\\notin ", "≡": "\\equiv ", "∼": "\\sim ", "⋅": "\\cdot ",
    "∓": "\\mp ", "∝": "\\propto ", "∂": "\\partial ", "∇": "\\nabla ", "∀": "\\forall ",
    "∅": "\\emptyset ", "⇒": "\\Rightarrow ", "⇔": "\\Leftrightarrow ", "↔": "\\leftrightarrow ",
    "←": "\\leftarrow ", "↑": "\\uparrow ", "↓": "\\downarrow ", "∧": "\\wedge ", "∨": "\\vee ",
    "¬": "\\neg ", "≅": "\\cong ", "∡": "\\angle ", "⊙": "\\odot ", "∘": "\\circ ",
    ":": "{:}", "⟂": "\\perp ", "…": "\\ldots ", "<": "<", ">": ">", "∖": "\\setminus ", "⌀": "\\varnothing ",
}  # fmt: skip
#: characters in text mode
_TEXT = {
    "{": "\\{", "}": "\\}", "%": "\\%", "&": "\\&", "#": "\\#", "$": "\\$", "_": "\\_",
    "^": "\\^{}", "~": "\\~{}", "\\": "$\\backslash$", "§": "$\\S$", "–": "--", "—": "---",
    "°": "$^{\\circ}$", "·": "$\\cdot$", "−": "$-$", "′": "$'$", "″": "$''$", "‴": "$'''$",
    "<": "$<$", ">": "$>$", "|": "$|$", "…": "\\ldots{}", "«": "<<", "»": ">>",
    "“": "``", "”": "''", "‘": "`", "’": "'", "\u00a0": "~", "×": "$\\times$", "±": "$\\pm$",
    "№": "No.", "½": "1/2",
}  # fmt: skip
_ACCENTS = {
    "\u0301": "'", "\u0300": "`", "\u0302": "^", "\u0308": '"', "\u0303": "~", "\u0304": "=",
    "\u0306": "u", "\u030c": "v", "\u030a": "r", "\u0327": "c", "\u030b": "H", "\u0328": "k",
}  # fmt: skip
_SPECIAL_LETTERS = {"ß": "\\ss{}", "æ": "\\ae{}", "Æ": "\\AE{}", "ø": "\\o{}", "Ø": "\\O{}", "œ": "\\oe{}"}
_OPERATORS = frozenset("=+−-·×/<>≤≥≈≠±→")
#: words of capitals that are words, not points: MONGE, ISO; roman numerals (III, IV); sheet sizes (A3)
_CAPS_WORD = re.compile(r"[A-Z]{4,}|[IVX]{2,}|A[0-9]")
_TRAILING = ".,;:"
_PRIMES = frozenset("′″‴'")
#: a command's space where no letter follows: \\Gamma _{1} → \\Gamma_{1}
_TIGHT = re.compile(r"(\\[A-Za-z]+) (?![A-Za-z])")


def _accented(ch: str) -> str | None:
    """``é`` → ``\\'e``: a Latin letter with one accent LaTeX spells, or None."""
    d = unicodedata.normalize("NFD", ch)
    if len(d) == 2 and d[0].isascii() and d[0].isalpha() and d[1] in _ACCENTS:
        cmd = _ACCENTS[d[1]]
        return f"\\{cmd}{{{d[0]}}}" if cmd.isalpha() else f"\\{cmd}{d[0]}"
    return None


def _text_char(ch: str) -> str:
    if ch in _TEXT:
        return _TEXT[ch]
    if ch.isascii():
        return ch
    if ch in _GREEK:
        return f"$\\{_GREEK[ch]}$"
    if ch in _MATH and not ch.isascii():
        return f"${_MATH[ch].strip()}$"
    if ch in _SPECIAL_LETTERS:
        return _SPECIAL_LETTERS[ch]
    compat = _compatible(ch)
    if compat is not None:
        return "".join(_text_char(c) for c in compat)
    return _accented(ch) or ch


def _compatible(ch: str) -> str | None:
    """What a compatibility character stands for, as the lettering draws it (① → 1), or None."""
    k = unicodedata.normalize("NFKC", ch)
    return k if k != ch and all(c.isascii() or c in _MATH or c in _GREEK for c in k) else None


def _math_char(ch: str) -> str:
    if ch in _MATH:
        return _MATH[ch]
    if ch in _GREEK:
        return f"\\{_GREEK[ch]} "
    if ch in _GREEK_CAPS_LATIN:
        return _GREEK_CAPS_LATIN[ch]
    if ch.isascii():
        return ch
    compat = _compatible(ch)
    if compat is not None:
        return "".join(_math_char(c) for c in compat)
    acc = _accented(ch)
    return f"\\text{{{acc}}}" if acc else ch


def _math_word(chars: list[tuple[str, int]]) -> str:
    """One word in math mode: sub- and superscript runs as ``_{…}`` and ``^{…}``; the digits after
    a Greek letter as its subscript (``Γ1`` → ``\\Gamma_{1}``)."""
    levels = [lv for _, lv in chars]
    for i, (ch, lv) in enumerate(chars):
        if lv == 0 and ch in _GREEK:
            j = i + 1
            while j < len(chars) and chars[j][1] == 0 and chars[j][0].isdigit():
                j += 1
            if j > i + 1 and (j == len(chars) or not chars[j][0].isalnum()):
                levels[i + 1 : j] = [-1] * (j - i - 1)
    out: list[str] = []
    i = 0
    sup = False  # the base already has a superscript (a prime is one)
    while i < len(chars):
        lv = levels[i]
        if lv == 0:
            ch = chars[i][0]
            prime = ch in _PRIMES
            if prime and sup and levels[i - 1] != 0:
                out.append("{}")  # x′_B′ → x'_{B}{}': a second prime after the subscript, not a TeX error
            elif not prime:
                sup = False
            sup = sup or prime
            out.append(_math_char(ch))
            i += 1
            continue
        j = i
        while j < len(chars) and levels[j] == lv:
            j += 1
        inner = "".join(_math_char(c) for c, _ in chars[i:j]).strip()
        if lv > 0 and sup:
            out.append("{}")
        sup = sup or lv > 0
        out.append(("_{" if lv < 0 else "^{") + inner + "}")
        i = j
    return "".join(out).rstrip()


def _is_text(chars: list[tuple[str, int]]) -> bool:
    s = "".join(c for c, _ in chars)
    if (
        s == "a"
        or any(c in s for c in "–—§&%")
        or (all(lv == 0 for _, lv in chars) and _CAPS_WORD.fullmatch(s.strip("()[],.;:")))
    ):
        return True
    run = 0
    for c, lv in chars:
        run = (
            run + 1
            if (lv == 0 and "a" <= c <= "z") or (c.isalpha() and not c.isascii() and c not in _GREEK)
            else 0
        )
        if run >= 2:
            return True
    return False


def _is_operator(chars: list[tuple[str, int]]) -> bool:
    return all(c in _OPERATORS for c, _ in chars)


@lru_cache(maxsize=8192)
def latex(text: str) -> str:
    """``text`` (the lettering's markup) as LaTeX: words in text mode, symbols in math mode."""
    runs = lettering.runs(lettering.composed(text))
    words: list[list[tuple[str, int]]] = [[]]
    for ch, lv in runs:
        if lv == 0 and ch in " \t\n":
            words.append([])
        else:
            words[-1].append((ch, lv))
    parts: list[str] = []  # finished pieces joined by spaces
    formula: list[str] = []  # the math words of the formula being set
    prev_op = True

    def close() -> None:
        if formula:
            parts.append("$" + _TIGHT.sub(r"\1", "".join(formula)).strip() + "$")
            formula.clear()

    for k, w in enumerate(words):
        if not w:
            continue
        op = _is_operator(w)
        nxt = next((x for x in words[k + 1 :] if x), None)
        # an operator is math between math words (c = 20), text otherwise (a dash in prose)
        math = (bool(formula) and nxt is not None and not _is_text(nxt)) if op else not _is_text(w)
        if math:
            trail = ""
            if len(w) > 1 and w[-1][1] == 0 and w[-1][0] in _TRAILING and (nxt is None or _is_text(nxt)):
                w, trail = w[:-1], w[-1][0]  # a sentence's full stop or comma stays text
            piece = _math_word(w)
            if formula:
                sep = " " if (op or prev_op or formula[-1].endswith((",", ";"))) else "\\ "
                formula.append(sep)
            formula.append(piece)
            prev_op = op
            if trail:
                close()
                parts[-1] += trail
        else:
            close()
            parts.append("".join(_text_char(c) if lv == 0 else _sub_text(c, lv) for c, lv in w))
    close()
    return " ".join(parts)


def _sub_text(ch: str, level: int) -> str:
    return ("$_{" if level < 0 else "$^{") + _math_char(ch).strip() + "}$"

"""A self-contained HTML page that shows a person why each symbol got its confidence.

The page has no scripts, no links and no external resources (inline CSS only), so it opens anywhere, offline,
and is safe to mail around. Each piece of guidance is shown as its text with the symbols written over the
phrases they came from, each with its confidence, and the cues highlighted by type; a table per guidance
lists the symbols (with the affects that made each confidence) and the cues (with their rule ids and the
symbols they changed). Built on the public :class:`~lang2sym.guidance.Guidance` only.

Overlapping spans are layered per character: the text is cut at every span boundary and each piece carries
the classes of every span that covers it, so a filler inside an interregnum inside a phrase shows all three.
Phrases that overlap (several symbols from one phrase, or partly overlapping phrases) share one annotation.
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Sequence
from html import escape
from typing import TYPE_CHECKING

from .io.atomic import atomic_write

if TYPE_CHECKING:  # pragma: no cover
    from .guidance import Cue, Guidance
    from .trust import TrustConfig

#: Affect name per cue type (spec section 2); repair and repetition share A_rep.
AFFECT_NAMES = {"hesitation": "A_hes", "repair": "A_rep", "repetition": "A_rep", "uncertainty": "A_unc"}

#: Legend entries: (CSS class, label, what it marks).
LEGEND = (
    ("hesitation", "hesitation", "filled or silent pause: lowers the next phrase (A_hes)"),
    ("repair", "reparandum", "words taken back: their symbols are dropped"),
    ("interregnum", "interregnum", "editing term (\u201cI mean\u201d, \u201cno\u201d, \u201csorry\u201d)"),
    ("fix", "repair", "the words that replace the reparandum (A_rep)"),
    ("repetition", "repetition", "repeated words, collapsed: the phrase gets A_rep"),
    ("uncertainty", "uncertainty", "hedge: lowers the symbols in its scope (A_unc)"),
    ("scope", "scope", "what a hedge covers, through the last phrase it lowers"),
    ("landmark", "landmark", "reported, never a symbol"),
    (
        "unresolved",
        "unresolved",
        "a motion no symbol says (angle, map, floor, around): the route is incomplete",
    ),
)

CSS = """
body { font: 15px/1.5 system-ui, sans-serif; color: #222; margin: 1.5em 2em; max-width: 62em; }
h1 { font-size: 1.3em; margin: 0 0 .4em; }
h2 { font-size: 1.05em; margin: 1.6em 0 .3em; border-top: 1px solid #ccc; padding-top: .8em; }
.tau { font-weight: normal; color: #444; margin-left: 1em; }
.text { font-size: 1.25em; line-height: 2.9; white-space: pre-wrap; margin: .2em 0; }
.empty { color: #888; font-style: italic; }
ruby { ruby-position: over; }
ruby > .phrase { border: 1px solid #9ab; border-radius: 3px; padding: 0 2px; }
rt { font-size: .62em; line-height: 1.2; }
.sym { display: inline-block; border-radius: 3px; padding: 0 .3em; margin: 0 .1em; font-weight: 600;
       color: #fff; font-family: ui-monospace, monospace; }
.sym sub { font-weight: normal; font-size: .75em; opacity: .85; }
.sym .conf { font-weight: normal; margin-left: .25em; }
.high { background: #2d7a3e; } .mid { background: #b7791f; } .low { background: #b83232; }
.hesitation { background: #ffe08a; }
.uncertainty { background: #e2d2ff; }
.fix { background: #cdeecd; }
.hesitation.uncertainty { background: linear-gradient(#ffe08a 50%, #e2d2ff 50%); }
.hesitation.fix { background: linear-gradient(#ffe08a 50%, #cdeecd 50%); }
.uncertainty.fix { background: linear-gradient(#e2d2ff 50%, #cdeecd 50%); }
.repair { text-decoration: line-through 2px #c0392b; color: #8a2a20; }
.repetition { text-decoration: line-through 2px #e08e0b; color: #8a5a10; }
.interregnum { font-style: italic; color: #666; }
.scope { border-bottom: 2px dotted #7a3fd1; }
.landmark { color: #0b6e6e; font-weight: 600; }
.unresolved { background: #ffd0d0; border-bottom: 2px solid #b83232; }
.incomplete { color: #b83232; font-weight: 600; margin-left: 1em; }
.cue-ref { font-size: .6em; color: #555; vertical-align: super; line-height: 0; }
table { border-collapse: collapse; margin: .6em 0; font-size: .88em; }
td.why { white-space: nowrap; }
th, td { border: 1px solid #ccc; padding: .15em .5em; text-align: left; vertical-align: top; }
th { background: #f3f3f3; }
td.num { text-align: right; font-family: ui-monospace, monospace; }
.legend { font-size: .85em; line-height: 1.35; }
.legend span.sample { padding: 0 .3em; margin-right: .4em; }
.legend li { list-style: none; margin: .1em 0; }
.legend ul { padding: 0; margin: .3em 0; columns: 2; column-gap: 2em; }
.legend p.badges { margin: .2em 0; }
.fluent, .note { color: #555; }
"""


def number(value: float) -> str:
    """A confidence or tau_h as the page prints it: rounded to 4 places, as in the JSON record."""
    return repr(round(value, 4))


def confidence_class(value: float) -> str:
    """``high`` (1.0), ``mid`` (0.5 up to 1) or ``low`` (under 0.5): the colour of a symbol's badge."""
    return "high" if value >= 1 - 1e-9 else "mid" if value >= 0.5 - 1e-9 else "low"


def render_page(
    guidance: Iterable[Guidance],
    *,
    labels: Sequence[str] | None = None,
    config: TrustConfig | None = None,
    title: str = "lang2sym: symbols, cues and trust",
) -> str:
    """One HTML page for one or more pieces of guidance.

    ``labels`` names each section (default "Guidance 1", "Guidance 2", ...). With ``config`` (the
    :class:`~lang2sym.trust.TrustConfig` the guidance was symbolized with) the symbol table shows the affect
    values multiplied, e.g. ``0.75 x 0.5 = 0.375``; without it, only their names (``A_rep x A_hes``).
    """
    items = list(guidance)
    if labels is not None and len(labels) != len(items):
        raise ValueError(f"{len(labels)} labels for {len(items)} pieces of guidance")
    sections = [
        _section(g, labels[k] if labels is not None else f"Guidance {k + 1}", k, config)
        for k, g in enumerate(items)
    ]
    return "".join(
        [
            '<!DOCTYPE html>\n<html lang="en">\n<head>\n<meta charset="utf-8">\n',
            f"<title>{escape(title)}</title>\n<style>{CSS}</style>\n</head>\n<body>\n",
            f"<h1>{escape(title)}</h1>\n",
            _legend(config),
            *sections,
            "</body>\n</html>\n",
        ]
    )


def write_page(path: str | os.PathLike, guidance: Iterable[Guidance], **options) -> None:
    """Write :func:`render_page` (same options) to ``path`` with :func:`lang2sym.io.atomic.atomic_write`: a
    regular file is replaced only once the page is complete; a device, FIFO or symlink is written through."""
    page = render_page(guidance, **options)
    with atomic_write(path) as out:
        out.write(page)


# -- one section -------------------------------------------------------------------------------------------
def _section(g: Guidance, label: str, k: int, config: TrustConfig | None) -> str:
    if g.tau_h is None:
        tau = "tau_h = none (no symbols)"
    else:
        tau = f"tau_h = {number(g.tau_h)}"
        if g.symbols:
            tau += " = mean(" + ", ".join(number(s.confidence) for s in g.symbols) + ")"
    incomplete = '<span class="incomplete">incomplete: ask again</span>' if g.unresolved else ""
    parts = [
        f'<section class="guidance" id="g{k}">\n',
        f'<h2>{escape(label)}<span class="tau">{escape(tau)}</span>{incomplete}</h2>\n',
        f'<p class="text">{_annotated_text(g)}</p>\n',
        _symbol_table(g, config),
        _cue_table(g),
        _unresolved_table(g),
    ]
    if g.fluent_text != g.text:
        parts.append(f'<p class="fluent">fluent text: {escape(g.fluent_text)}</p>\n')
    parts.append("</section>\n")
    return "".join(parts)


def _layers(g: Guidance) -> list[tuple[int, int, str, int | None]]:
    """Every highlighted span as (start, end, CSS class, cue index or None)."""
    n = len(g.text)
    out: list[tuple[int, int, str, int | None]] = []
    for i, cue in enumerate(g.cues):
        out.append((cue.start, cue.end, _type_class(cue), i))
        if cue.interregnum is not None:
            out.append((*cue.interregnum, "interregnum", i))
        if cue.repair is not None:
            out.append((*cue.repair, "fix", i))
        if cue.type == "uncertainty":
            out.append((*_scope(g, cue), "scope", i))
    out.extend((lm.start, lm.end, "landmark", None) for lm in g.landmarks)
    out.extend((u.start, u.end, "unresolved", None) for u in g.unresolved)
    clamped = [(max(0, min(a, n)), max(0, min(b, n)), css, i) for a, b, css, i in out]
    return [span for span in clamped if span[0] < span[1]]


def _type_class(cue: Cue) -> str:
    return cue.type if cue.type in AFFECT_NAMES else "other"


def _scope(g: Guidance, cue: Cue) -> tuple[int, int]:
    """From the hedge (or the first phrase it lowers, when that comes first) through the last phrase."""
    phrases = [g.symbols[s] for s in cue.symbols if 0 <= s < len(g.symbols)]
    return min([cue.start, *(p.start for p in phrases)]), max([cue.end, *(p.end for p in phrases)])


def _phrase_groups(g: Guidance) -> list[tuple[int, int, list[int]]]:
    """Phrases merged where they overlap, in text order: (start, end, symbol indices)."""
    groups: list[tuple[int, int, list[int]]] = []
    n = len(g.text)
    for k in sorted(range(len(g.symbols)), key=lambda k: (g.symbols[k].start, k)):
        start, end = max(0, min(g.symbols[k].start, n)), max(0, min(g.symbols[k].end, n))
        if groups and start < groups[-1][1]:
            a, b, members = groups[-1]
            groups[-1] = (a, max(b, end), [*members, k])
        else:
            groups.append((start, max(start, end), [k]))
    return groups


def _annotated_text(g: Guidance) -> str:
    """The text cut at every span boundary; each piece wrapped in the classes of the spans over it.

    One sweep over the boundaries, keeping the spans that are open, so the work grows with the text and the
    number of spans, not with their product.
    """
    if not g.text:
        return '<span class="empty">(empty text)</span>'
    n = len(g.text)
    layers = _layers(g)
    opening: dict[int, list[int]] = {}
    closing: dict[int, list[int]] = {}
    for k, (a, b, _, _) in enumerate(layers):
        opening.setdefault(a, []).append(k)
        closing.setdefault(b, []).append(k)
    phrases: dict[int, tuple[int, list[int]]] = {}  # start -> (end, symbol indices)
    empty: dict[int, list[list[int]]] = {}  # zero-length phrases: an annotation over no text
    for a, b, members in _phrase_groups(g):
        if a < b:
            phrases[a] = (b, members)
        else:
            empty.setdefault(a, []).append(members)
    cue_refs: dict[int, list[int]] = {}
    for i, cue in enumerate(g.cues):
        cue_refs.setdefault(max(0, min(cue.start, n)), []).append(i)
    bounds = sorted({0, n, *opening, *closing, *phrases, *(end for end, _ in phrases.values())})
    html: list[str] = []
    active: dict[int, tuple[str, int | None]] = {}
    phrase_end = None
    for a, b in zip(bounds, bounds[1:], strict=False):
        for k in closing.get(a, ()):
            active.pop(k, None)
        for k in opening.get(a, ()):
            active[k] = layers[k][2:]
        html.extend(_empty_phrase(g, m) for m in empty.get(a, ()))
        if a in phrases:
            html.append('<ruby><span class="phrase">')
            phrase_end, members = phrases[a]
        html.extend(f'<span class="cue-ref">{i}</span>' for i in cue_refs.get(a, ()))
        html.append(_piece(g.text[a:b], list(active.values())))
        if b == phrase_end:
            html.append(f"</span><rt>{_badges(g, members)}</rt></ruby>")
            phrase_end = None
    html.extend(_empty_phrase(g, m) for m in empty.get(n, ()))
    return "".join(html)


def _empty_phrase(g: Guidance, members: list[int]) -> str:
    return f'<ruby><span class="phrase"></span><rt>{_badges(g, members)}</rt></ruby>'


def _piece(text: str, covering: list[tuple[str, int | None]]) -> str:
    if not covering:
        return escape(text)
    classes = sorted({css for css, _ in covering})
    cues = sorted({i for _, i in covering if i is not None})
    attrs = f' class="{" ".join(classes)}"'
    if cues:
        attrs += f' data-cues="{" ".join(map(str, cues))}"'
    return f"<span{attrs}>{escape(text)}</span>"


def _badges(g: Guidance, members: list[int]) -> str:
    return "".join(
        f'<span class="sym {confidence_class(g.symbols[k].confidence)}" data-symbol="{k}">'
        f"{escape(g.symbols[k].direction)}<sub>{k}</sub>"
        f'<span class="conf">{number(g.symbols[k].confidence)}</span></span>'
        for k in sorted(members)
    )


def _why(g: Guidance, k: int, config: TrustConfig | None) -> str:
    """The affects that made symbol k's confidence, once per affect (repair and repetition share A_rep)."""
    names: dict[str, float | None] = {}
    for i in g.symbols[k].cues:
        if 0 <= i < len(g.cues) and g.cues[i].type in AFFECT_NAMES:
            cue_type = g.cues[i].type
            names[AFFECT_NAMES[cue_type]] = config.affect(cue_type) if config is not None else None
    if not names:
        return "1.0 (no cue)"
    text = "1.0 \u00d7 " + " \u00d7 ".join(sorted(names))
    if config is not None:
        values = " \u00d7 ".join(repr(v) for _, v in sorted(names.items()))
        text += f" = {values} = {number(g.symbols[k].confidence)}"
    return text


def _symbol_table(g: Guidance, config: TrustConfig | None) -> str:
    if not g.symbols:
        return '<p class="note">No symbols: nothing here gives a direction, so tau_h is none (not 0).</p>\n'
    rows = []
    for k, s in enumerate(g.symbols):
        cues = ", ".join(f"{g.cues[i].type} {i}" if 0 <= i < len(g.cues) else f"cue {i}" for i in s.cues)
        rows.append(
            f'<tr><td class="num">{k}</td><td><span class="sym {confidence_class(s.confidence)}">'
            f'{escape(s.direction)}</span></td><td class="num">{number(s.confidence)}</td>'
            f"<td>{escape(s.text)}</td><td>{escape(s.rule)}</td><td>{escape(cues) or '-'}</td>"
            f'<td class="why">{escape(_why(g, k, config))}</td></tr>\n'
        )
    return (
        '<table class="symbols">\n<tr><th>#</th><th>symbol</th><th>confidence</th><th>phrase</th>'
        "<th>rule</th><th>cues</th><th>why</th></tr>\n" + "".join(rows) + "</table>\n"
    )


def _cue_table(g: Guidance) -> str:
    if not g.cues:
        return '<p class="note">No cues: every symbol keeps confidence 1.0.</p>\n'
    rows = []
    for i, cue in enumerate(g.cues):
        changed = ", ".join(
            f"{k} {g.symbols[k].direction}" if 0 <= k < len(g.symbols) else str(k) for k in cue.symbols
        )
        rows.append(
            f'<tr><td class="num">{i}</td><td><span class="{_type_class(cue)}">{escape(cue.type)}</span>'
            f'</td><td>{escape(cue.text)}</td><td class="num">{cue.start}:{cue.end}</td>'
            f"<td>{escape(cue.rule)}</td><td>{escape(changed) or 'none'}</td>"
            f"<td>{escape(_cue_details(g, cue))}</td></tr>\n"
        )
    return (
        '<table class="cues">\n<tr><th>#</th><th>cue</th><th>text</th><th>span</th><th>rule</th>'
        "<th>symbols changed</th><th>details</th></tr>\n" + "".join(rows) + "</table>\n"
    )


def _unresolved_table(g: Guidance) -> str:
    """The motions no symbol says, with their kind, rule and why (nothing when the route is complete)."""
    if not g.unresolved:
        return ""
    rows = "".join(
        f'<tr><td><span class="unresolved">{escape(u.kind)}</span></td><td>{escape(u.text)}</td>'
        f'<td class="num">{u.start}:{u.end}</td><td>{escape(u.rule)}</td><td>{escape(u.why)}</td></tr>\n'
        for u in g.unresolved
    )
    return (
        '<p class="note">Not complete: these motions gave no symbol, so the symbols are only part of the '
        "route.</p>\n"
        '<table class="unresolved-spans">\n<tr><th>kind</th><th>text</th><th>span</th><th>rule</th>'
        "<th>why</th></tr>\n" + rows + "</table>\n"
    )


def _cue_details(g: Guidance, cue: Cue) -> str:
    details = []
    if cue.interregnum is not None:
        a, b = cue.interregnum
        details.append(f"interregnum \u201c{g.text[a:b]}\u201d {a}:{b}")
    if cue.repair is not None:
        a, b = cue.repair
        details.append(f"repaired by \u201c{g.text[a:b]}\u201d {a}:{b}")
    if cue.type == "uncertainty":
        a, b = _scope(g, cue)
        details.append(f"scope \u201c{g.text[a:b]}\u201d {a}:{b}")
    if cue.pause_s is not None:
        details.append(f"pause {cue.pause_s:.2f} s")
    if not cue.symbols:
        details.append("changes no symbol")
    return "; ".join(details)


def _legend(config: TrustConfig | None) -> str:
    items = "".join(
        f'<li><span class="sample {css}">{escape(label)}</span>{escape(what)}</li>\n'
        for css, label, what in LEGEND
    )
    badges = (
        '<p class="badges"><span class="sym high">U<span class="conf">1.0</span></span>'
        '<span class="sym mid">L<span class="conf">0.5</span></span>'
        '<span class="sym low">R<span class="conf">0.25</span></span> '
        "a symbol and its confidence, over the phrase it came from (subscript: its index; small "
        "numbers in the text: cue indices). Confidence is 1.0 times each affect that applies, once.</p>\n"
    )
    affects = "tau_h is the mean confidence of the symbols."
    if config is not None:
        values = f"A_hes = {config.a_hes}, A_rep = {config.a_rep}, A_unc = {config.a_unc}"
        affects = f"Affects: {values}. {affects}"
    return f'<div class="legend">{badges}<ul>\n{items}</ul>\n<p class="note">{escape(affects)}</p></div>\n'

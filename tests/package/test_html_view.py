"""The HTML view: a self-contained page, parsed with the stdlib parser, that shows every symbol and cue."""

from __future__ import annotations

import stat
import subprocess
import sys
from html.parser import HTMLParser

import pytest
from lang2sym.cli.app import app
from typer.testing import CliRunner

from lang2sym import Cue, Guidance, Symbol, TrustConfig
from lang2sym.html_view import number, render_page, write_page

RICH = "Take a right, uh, I mean take a left, then I think it's the the second right past the kitchen"
NASTY = "<script>alert(\"x\")</script> go left & then 'right' \u2014 caf\u00e9 \u5de6 </p><b>"


class Node:
    def __init__(self, tag: str, attrs: dict[str, str | None], parent: Node | None):
        self.tag, self.attrs, self.parent = tag, attrs, parent
        self.children: list[Node | str] = []

    @property
    def classes(self) -> set[str]:
        return set((self.attrs.get("class") or "").split())

    def text(self, skip=lambda node: False) -> str:
        return "".join(
            c if isinstance(c, str) else c.text(skip)
            for c in self.children
            if isinstance(c, str) or not skip(c)
        )

    def walk(self):
        for c in self.children:
            if isinstance(c, Node):
                yield c
                yield from c.walk()


class TreeBuilder(HTMLParser):
    VOID = {"meta", "br", "img", "link", "hr", "input"}

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.root = Node("#root", {}, None)
        self.node = self.root
        self.tags: list[str] = []

    def handle_starttag(self, tag, attrs):
        self.tags.append(tag)
        node = Node(tag, dict(attrs), self.node)
        self.node.children.append(node)
        if tag not in self.VOID:
            self.node = node

    def handle_endtag(self, tag):
        assert self.node.tag == tag, f"</{tag}> closes <{self.node.tag}>"
        self.node = self.node.parent

    def handle_data(self, data):
        self.node.children.append(data)


def parse(page: str) -> Node:
    builder = TreeBuilder()
    builder.feed(page)
    builder.close()
    assert builder.node is builder.root, "unclosed elements"
    return builder.root


def find(root: Node, tag: str, cls: str | None = None) -> list[Node]:
    return [n for n in root.walk() if n.tag == tag and (cls is None or cls in n.classes)]


def shown_text(paragraph: Node) -> str:
    """The guidance text as a reader sees it: without the badges over phrases and the cue numbers."""
    return paragraph.text(skip=lambda n: n.tag == "rt" or "cue-ref" in n.classes)


def pieces(paragraph: Node, cls: str, cue: int) -> str:
    spans = [n for n in find(paragraph, "span", cls) if str(cue) in (n.attrs.get("data-cues") or "").split()]
    return "".join(n.text() for n in spans)


@pytest.fixture(scope="module")
def rich(symbolizer) -> Guidance:
    g = symbolizer(RICH)
    assert {c.type for c in g.cues} == {"repair", "hesitation", "uncertainty", "repetition"}
    return g


def test_page_is_self_contained(rich):
    page = rich.to_html()
    assert page.startswith("<!DOCTYPE html>")
    tree = parse(page)
    tags = {n.tag for n in tree.walk()}
    assert "script" not in tags and "link" not in tags and "img" not in tags and "iframe" not in tags
    assert len(find(tree, "style")) == 1
    assert not any("src" in n.attrs or "href" in n.attrs or n.tag.startswith("on") for n in tree.walk())
    assert not any(a.startswith("on") for n in tree.walk() for a in n.attrs)
    lowered = page.lower()
    assert "http://" not in lowered and "https://" not in lowered
    assert "url(" not in lowered and "@import" not in lowered and "@font-face" not in lowered


def test_every_symbol_over_its_phrase_with_its_confidence(rich):
    tree = parse(rich.to_html())
    (para,) = find(tree, "p", "text")
    assert shown_text(para) == rich.text  # the layering neither loses nor repeats a character
    badges = {int(n.attrs["data-symbol"]): n for n in find(para, "span", "sym")}
    assert sorted(badges) == list(range(len(rich.symbols))) == [0, 1, 2]
    for k, s in enumerate(rich.symbols):
        assert badges[k].text() == f"{s.direction}{k}{number(s.confidence)}"
        ruby = badges[k].parent.parent
        assert ruby.tag == "ruby"
        (phrase,) = [c for c in ruby.children if isinstance(c, Node) and "phrase" in c.classes]
        assert shown_text(phrase) == s.text
    # two symbols from one phrase share one annotation
    assert len(find(para, "ruby")) == 2


def test_every_cue_highlighted_by_type(rich):
    tree = parse(rich.to_html())
    (para,) = find(tree, "p", "text")
    for i, cue in enumerate(rich.cues):
        assert pieces(para, cue.type, i) == rich.text[cue.start : cue.end], cue
    repair = next(i for i, c in enumerate(rich.cues) if c.type == "repair")
    assert pieces(para, "interregnum", repair) == "I mean"
    assert pieces(para, "fix", repair) == "take a left"
    repetition = next(i for i, c in enumerate(rich.cues) if c.type == "repetition")
    assert pieces(para, "repetition", repetition) == "the"
    assert pieces(para, "fix", repetition) == "the"
    hedge = next(i for i, c in enumerate(rich.cues) if c.type == "uncertainty")
    assert pieces(para, "scope", hedge) == "I think it's the the second right"
    assert "the kitchen" == "".join(n.text() for n in find(para, "span", "landmark"))


def test_tables_give_rules_changed_symbols_and_tau(rich):
    page = rich.to_html(config=TrustConfig())
    tree = parse(page)
    (cue_table,) = find(tree, "table", "cues")
    rows = [[td.text() for td in find(tr, "td")] for tr in find(cue_table, "tr")[1:]]
    assert [(r[1], r[4], r[5]) for r in rows] == [
        ("repair", "et.i_mean", "0 L"),
        ("hesitation", "hes.uh", "0 L"),
        ("uncertainty", "unc.i_think", "1 U, 2 R"),
        ("repetition", "rep.repetition", "1 U, 2 R"),
    ]
    (symbol_table,) = find(tree, "table", "symbols")
    why = [tr.text() for tr in find(symbol_table, "td", "why")]
    assert why[0] == "1.0 \u00d7 A_hes \u00d7 A_rep = 0.5 \u00d7 0.75 = 0.375"
    assert "tau_h = 0.375 = mean(0.375, 0.375, 0.375)" in find(tree, "h2")[0].text()
    # without the config only the affect names: the page cannot know the values
    assert "1.0 \u00d7 A_hes \u00d7 A_rep</td>" in rich.to_html()


def test_custom_affects_are_shown(symbolizer):
    g = Guidance(
        "go straight, um, left",
        symbols=(
            Symbol("U", 1.0, 0, 11, "go straight", "sym.straight"),
            Symbol("L", 0.2, 17, 21, "left", "x", (0,)),
        ),
        cues=(Cue("hesitation", "um", 13, 15, "hes.um", (1,)),),
        tau_h=0.6,
    )
    page = render_page([g], config=TrustConfig(a_hes=0.2))
    assert "1.0 \u00d7 A_hes = 0.2 = 0.2" in page and "A_hes = 0.2," in page


def test_escaping(symbolizer):
    g = symbolizer(NASTY)
    page = render_page([g], labels=['<i>"quoted" & </h2>'], title="<b>t</b>")
    assert "<script" not in page and "<b>" not in page and "<i>" not in page
    tree = parse(page)
    assert "script" not in {n.tag for n in tree.walk()}
    (para,) = find(tree, "p", "text")
    assert shown_text(para) == NASTY
    assert find(tree, "h2")[0].children[0] == '<i>"quoted" & </h2>'
    assert find(tree, "title")[0].text() == "<b>t</b>"

    # markup inside highlighted spans, phrases, cue texts and rule ids is escaped too
    text = 'go <b>"left"</b> & uh <i>'
    g = Guidance(
        text,
        symbols=(Symbol("L", 0.5, 0, 16, text[:16], "<rule>", (0,)),),
        cues=(Cue("hesitation", "uh <i>", 19, 25, 'h"<x>', (0,)),),
        tau_h=0.5,
    )
    page = g.to_html()
    assert "<b>" not in page and "<i>" not in page and "<x>" not in page and "<rule>" not in page
    tree = parse(page)
    assert shown_text(find(tree, "p", "text")[0]) == text
    assert pieces(find(tree, "p", "text")[0], "hesitation", 0) == "uh <i>"
    cells = [td.text() for td in find(find(tree, "table", "cues")[0], "td")]
    assert "uh <i>" in cells and 'h"<x>' in cells


def test_empty_text_and_no_symbols(symbolizer):
    tree = parse(render_page([symbolizer(""), symbolizer("The lab is on your right")]))
    sections = find(tree, "section", "guidance")
    assert len(sections) == 2
    assert find(sections[0], "p", "text")[0].text() == "(empty text)"
    for section in sections:
        assert "tau_h = none (no symbols)" in find(section, "h2")[0].text()
        assert not find(section, "table", "symbols") and not find(section, "ruby")
    assert shown_text(find(sections[1], "p", "text")[0]) == "The lab is on your right"


def test_many_texts_in_one_page(symbolizer):
    texts = ["turn left", "go straight and err take the second left", "It's probably the first right"]
    page = render_page(symbolizer.pipe(texts), labels=["a-1", "a-2", "a-3"])
    tree = parse(page)
    sections = find(tree, "section", "guidance")
    assert [find(s, "h2")[0].children[0] for s in sections] == ["a-1", "a-2", "a-3"]
    assert [shown_text(find(s, "p", "text")[0]) for s in sections] == texts
    assert page.count('class="legend"') == 1
    with pytest.raises(ValueError, match="2 labels for 3"):
        render_page(symbolizer.pipe(texts), labels=["x", "y"])


def test_overlapping_phrases_share_one_annotation_and_bad_spans_are_clamped():
    text = "go down the hall and left"
    g = Guidance(
        text,
        symbols=(
            Symbol("U", 1.0, 0, 16, text[0:16], "r"),
            Symbol("U*", 0.5, 3, 25, text[3:25], "r", (0,)),
            Symbol("L", 0.5, 21, 25, "left", "r", (0,)),
        ),
        cues=(Cue("uncertainty", "x", 10, 99, "u", (1, 2)), Cue("pause", "", 5, 5, "p")),
        tau_h=2 / 3,
    )
    tree = parse(g.to_html())
    (para,) = find(tree, "p", "text")
    assert shown_text(para) == text
    (ruby,) = find(para, "ruby")
    assert [b.attrs["data-symbol"] for b in find(ruby, "span", "sym")] == ["0", "1", "2"]
    assert pieces(para, "uncertainty", 0) == text[10:]


def test_zero_length_phrases_still_show_their_symbol():
    text = "left then"
    g = Guidance(
        text,
        symbols=(
            Symbol("L", 1.0, 0, 4, "left", "r"),
            Symbol("U", 1.0, 4, 4, "", "r"),
            Symbol("R", 1.0, 9, 9, "", "r"),
        ),
        tau_h=1.0,
    )
    tree = parse(g.to_html())
    (para,) = find(tree, "p", "text")
    assert shown_text(para) == text
    assert [b.attrs["data-symbol"] for b in find(para, "span", "sym")] == ["0", "1", "2"]
    assert len(find(para, "ruby")) == 3


def test_a_long_text_with_many_cues(symbolizer):
    text = " ".join(["uh, take the the first left, no, right, I think."] * 150)
    g = symbolizer(text)
    assert len(g.cues) >= 600 and len(g.symbols) >= 150
    tree = parse(g.to_html())
    (para,) = find(tree, "p", "text")
    assert shown_text(para) == text
    assert len(find(para, "span", "sym")) == len(g.symbols)
    last = len(g.cues) - 1
    assert pieces(para, g.cues[last].type, last) == text[g.cues[last].start : g.cues[last].end]


def test_write_page_replaces_a_file_and_writes_through_a_symlink(tmp_path, symbolizer):
    # lang2sym.io.atomic.atomic_write does the work (tested in test_io.py); here: the page goes through it
    # whole
    g = symbolizer("turn left")
    target = tmp_path / "page.html"
    target.write_text("old")
    target.chmod(0o640)
    write_page(target, [g], labels=["\u5de6"])
    assert target.read_text(encoding="utf-8") == render_page([g], labels=["\u5de6"])
    assert stat.S_IMODE(target.stat().st_mode) == 0o640
    assert [p.name for p in tmp_path.iterdir()] == ["page.html"]  # no temporary file left
    link = tmp_path / "link.html"
    link.symlink_to(target)
    write_page(link, [])
    assert link.is_symlink() and "<section" not in target.read_text()
    with pytest.raises(IsADirectoryError):
        write_page(tmp_path, [g])


def test_cli_html(tmp_path):
    runner = CliRunner()
    out = tmp_path / "out.html"
    result = runner.invoke(app, ["symbolize", RICH, "--html", str(out), "--format", "json", "--a-unc", "0.4"])
    assert result.exit_code == 0, result.stderr
    page = out.read_text(encoding="utf-8")
    tree = parse(page)
    assert shown_text(find(tree, "p", "text")[0]) == RICH
    assert "A_unc = 0.4" in page and "0.75 \u00d7 0.4 = 0.3" in page
    assert '"symbols": ["L", "U", "R"]' in result.stdout  # the record is still printed

    result = runner.invoke(app, ["symbolize", "--input", str(tmp_path / "x.txt"), "--html", str(out)])
    assert result.exit_code == 2 and "--html shows one TEXT" in result.stderr
    result = runner.invoke(app, ["symbolize", "turn left", "--html", str(tmp_path)])
    assert result.exit_code == 2 and "is a directory; give a file name" in result.stderr
    assert result.stdout == ""  # refused before the record is printed
    result = runner.invoke(app, ["symbolize", "turn left", "--html", str(tmp_path / "no" / "p.html")])
    assert result.exit_code == 2 and "does not exist" in result.stderr


def heavy_modules_after(statement: str) -> list[str]:
    """The heavy modules that running ``statement`` in a fresh interpreter imports."""
    heavy = ("spacy", "pandas", "dask", "distributed", "torch")
    code = f"import sys; {statement}; print(' '.join(m for m in {heavy!r} if m in sys.modules))"
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    return run.stdout.split()


def test_the_view_and_the_frame_module_stay_light():
    # the CLI and the page need none of them; the frame needs pandas, and dask only on a cluster
    assert heavy_modules_after("import lang2sym.html_view; from lang2sym.cli.app import app") == []
    assert heavy_modules_after("import lang2sym.frame") == ["pandas"]

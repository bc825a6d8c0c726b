"""The progress bar of one long recording: only from a minute of audio, only on a terminal."""

from __future__ import annotations

import io
import sys

from cli.output import audio_progress


class _Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def _run(monkeypatch, stream, reports) -> str:
    monkeypatch.setattr(sys, "stderr", stream)
    with audio_progress("recognizing") as report:
        for done, total in reports:
            report(done, total)
    return stream.getvalue()


def test_a_long_recording_on_a_terminal_gets_a_bar_that_reaches_its_end(monkeypatch):
    shown = _run(monkeypatch, _Terminal(), [(25.0, 90.0), (50.0, 90.0), (90.0, 90.0)])
    assert "recognizing" in shown and "100%" in shown


def test_no_bar_for_a_short_recording_or_off_a_terminal(monkeypatch):
    assert _run(monkeypatch, _Terminal(), [(30.0, 30.0)]) == ""
    assert _run(monkeypatch, io.StringIO(), [(25.0, 90.0), (90.0, 90.0)]) == ""

"""Word timings given as JSON: ours, Whisper-style and Vosk-style, checked and normalised to WordTiming.

- ours: ``[{"word": "go", "start": 0.12, "end": 0.3}, ...]`` (or ``{"words": [...]}``)
- Whisper-style (openai-whisper, faster-whisper, WhisperX): ``{"segments": [{"words": [{"word", "start",
  "end", ...}]}]}``
- Vosk-style: ``{"result": [{"word", "start", "end", "conf"}], "text": ...}``, or a list of such objects
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

from ..guidance import WordTiming
from .types import AudioError

#: Given timings may overrun the audio by this much (recognisers round to frames) before it is an error.
END_SLACK_S = 0.25


def read_words(words: Any, label: str) -> list[WordTiming]:
    """Word timings from a JSON file path or parsed JSON; AudioError (naming ``label``) if malformed."""
    if isinstance(words, str | Path):
        path = Path(words)
        try:
            data = json.loads(path.read_text(encoding="utf-8"))
        except FileNotFoundError:
            raise AudioError(f"{label}: word timings {path}: no such file") from None
        except (OSError, UnicodeDecodeError) as exc:
            raise AudioError(f"{label}: word timings {path}: cannot read ({exc})") from None
        except json.JSONDecodeError as exc:
            raise AudioError(
                f"{label}: word timings {path}: not valid JSON: {exc.msg} at line {exc.lineno}"
            ) from None
        label = f"{label}: word timings {path}"
    else:
        data, label = words, f"{label}: word timings"
    return _check(_entries(data, label), label)


def _entries(data: Any, label: str) -> list[Any]:
    if isinstance(data, dict):
        if isinstance(data.get("segments"), list):  # Whisper-style
            entries = []
            for k, segment in enumerate(data["segments"]):
                if not isinstance(segment, dict) or not isinstance(segment.get("words"), list):
                    raise AudioError(f"{label}: segments[{k}] has no 'words' list (were word timestamps on?)")
                entries.extend(segment["words"])
            return entries
        for key in ("result", "words"):  # Vosk-style, or ours wrapped
            if isinstance(data.get(key), list):
                return data[key]
        raise AudioError(
            f"{label}: expected a list of words, or an object with 'segments', 'result' or 'words'"
        )
    if isinstance(data, list):
        if data and all(isinstance(d, dict) and isinstance(d.get("result"), list) for d in data):
            return [w for d in data for w in d["result"]]  # several Vosk results
        return data
    raise AudioError(f"{label}: expected a JSON list or object, got {type(data).__name__}")


def _check(entries: list[Any], label: str) -> list[WordTiming]:
    out: list[WordTiming] = []
    for k, entry in enumerate(entries):
        where = f"{label}: word {k}"
        if not isinstance(entry, dict):
            raise AudioError(f"{where} is {type(entry).__name__}, not an object with word/start/end")
        word = entry.get("word", entry.get("text"))
        if not isinstance(word, str):
            raise AudioError(f"{where} has no 'word' string")
        start, end = (
            _seconds(entry.get(key), f"{where} ({word.strip()!r}) '{key}'") for key in ("start", "end")
        )
        if end < start:
            raise AudioError(f"{where} ({word.strip()!r}) ends ({end}) before it starts ({start})")
        if out and start < out[-1].start:
            raise AudioError(f"{where} ({word.strip()!r}) starts at {start}, before the word ahead of it")
        if word.strip():
            out.append(WordTiming(word.strip(), start, end))
    if not out:
        raise AudioError(f"{label}: has no words")
    return out


def _seconds(value: Any, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise AudioError(f"{where} must be a number of seconds, got {value!r}")
    if not math.isfinite(value) or value < 0:
        raise AudioError(f"{where} must be a finite number >= 0, got {value!r}")
    return float(value)


def check_fits(words: list[WordTiming], duration_s: float, label: str) -> None:
    """AudioError when the timings run past the end of the audio (they belong to another recording)."""
    last = max(w.end for w in words)
    if last > duration_s + END_SLACK_S:
        raise AudioError(
            f"{label}: word timings run to {last:.2f} s but the audio is {duration_s:.2f} s long "
            "(are they for this recording?)"
        )

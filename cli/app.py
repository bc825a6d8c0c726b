"""The ``lang2sym`` command line. Only typer loads at start-up; each command imports what it needs.

Exit codes, for every command: 0 success; 1 some input lines were bad (each got an error record) or the
dataset has problems; 2 the input could not be read or the options are wrong; 130 Ctrl-C (SIGINT); 141 the
reader of stdout went away (``| head``: 128 + SIGPIPE, quietly); 143 SIGTERM (an output file is left as it
was).
"""

from __future__ import annotations

import os
import sys
from typing import Annotated

import typer
from typer.core import TyperGroup

from .analyze_cmd import analyze_command
from .dataset_cmd import dataset_app
from .errors import missing_extra
from .eval_cmd import eval_app
from .sim_cmd import sim_app
from .symbolize_cmd import symbolize_command

EXIT_BROKEN_PIPE = 128 + 13  # what a shell reports for a process killed by SIGPIPE


class _RootGroup(TyperGroup):
    """The root command: a closed stdout pipe ends any command quietly, with the shell's exit code; a
    missing optional extra is one line naming the install command (exit 2), whichever command met it."""

    def invoke(self, ctx):
        command = self._command_path(ctx)
        try:
            try:
                return super().invoke(ctx)
            finally:
                sys.stdout.flush()  # a write still buffered must fail here, not at interpreter exit
        except BrokenPipeError:
            _silence_stdout()
            raise typer.Exit(EXIT_BROKEN_PIPE) from None
        except ModuleNotFoundError as exc:
            missing_extra(exc, command)

    def _command_path(self, ctx) -> str:
        """``lang2sym sim train``: the (sub)commands named on the command line (read before invoke uses
        them up)."""
        # click keeps the command words in _protected_args (protected_args before click 8.2)
        words = getattr(ctx, "_protected_args", None) or getattr(ctx, "protected_args", None) or []
        names, group, args = ["lang2sym"], self, [*words, *ctx.args]
        while args and hasattr(group, "resolve_command"):
            try:
                name, group, args = group.resolve_command(ctx, args)
            except Exception:  # an unknown command: click says so itself
                break
            names.append(name or "")
        return " ".join(names)


def _silence_stdout() -> None:
    """Point stdout at /dev/null so that the flush at exit cannot raise BrokenPipeError again."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):  # io.UnsupportedOperation (no file descriptor) is a ValueError too
        pass


app = typer.Typer(
    name="lang2sym",
    cls=_RootGroup,
    help="Route guidance -> direction symbols (U L R D U*), affective cues and the human trust metric tau_h.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)
app.command("symbolize")(symbolize_command)
app.command("analyze")(analyze_command)
app.add_typer(dataset_app, name="dataset")
app.add_typer(eval_app, name="eval")
app.add_typer(sim_app, name="sim")


def _print_version(value: bool) -> None:
    if value:
        from lang2sym import __version__, _engine

        typer.echo(f"lang2sym {__version__} ({_engine.ENGINE} engine)")
        raise typer.Exit()


@app.callback()
def _options(
    version: Annotated[
        bool,
        typer.Option("--version", callback=_print_version, is_eager=True, help="Print the version and exit."),
    ] = False,
) -> None:
    """Options of lang2sym itself (the help text is the one given to typer.Typer)."""


def main() -> None:
    """Console-script entry point."""
    app()


if __name__ == "__main__":
    main()

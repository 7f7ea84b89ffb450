"""``tyrekit studio``: the browser app, served on this machine until Ctrl-C (needs the studio extra)."""

from __future__ import annotations

import argparse
import sys
import threading
import webbrowser

from tyrekit.cli.common import PROG, Commands, UserError, at_least

EPILOG = """\
example:
  tyrekit studio B1654run21.dat B1654run41.dat start.tir
  tyrekit studio --no-browser --port 5006
"""


def add_parser(commands: Commands) -> None:
    """Add ``studio`` to the subcommands of the ``tyrekit`` parser.

    Parameters
    ----------
    commands : Commands
        The subcommands.
    """
    studio = commands.add_parser(
        "studio",
        help="open the browser app: look at measured data, fit it, explore and edit the tyre",
        description="Serve tyrekit studio on this machine (127.0.0.1, a free port) and open it in the default "
        "browser; the FILES (measurement files and .tir) are opened in every tab. Stop with Ctrl-C.",
        epilog=EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    studio.add_argument("files", metavar="FILE", nargs="*", help="measurement files (.mat, .dat, .tdx, .csv), .tir")
    studio.add_argument("--port", type=at_least(int, 1), default=None, help="the port (default a free one)")
    studio.add_argument(
        "--host",
        default="127.0.0.1",
        help="the address to listen on (default 127.0.0.1; another makes the studio reachable from elsewhere)",
    )
    studio.add_argument("--no-browser", action="store_true", help="print the address only")
    studio.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Run ``tyrekit studio`` until Ctrl-C.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments.

    Returns
    -------
    int
        The exit status, 0.

    Raises
    ------
    UserError
        Without the studio extra, or for a file named that cannot be opened (checked before the server starts).
    """
    try:
        import panel  # noqa: F401
    except ImportError:
        raise UserError("tyrekit studio needs the studio extra: python -m pip install 'tyrekit[studio]'") from None
    from tyrekit.studio.server import LOCAL, read_files, start
    from tyrekit.studio.session import Session

    files = read_files(args.files)
    check = Session()
    for name, content in files:
        message = check.open(name, content)
        if message.level == "error":
            raise UserError(message.text)
    if args.host != LOCAL:
        print(
            f"{PROG}: warning: listening on {args.host}: the studio is reachable from other machines", file=sys.stderr
        )
    url, server = start(files, args.host, args.port)
    print(f"{PROG}: studio at {url} (Ctrl-C to stop)", file=sys.stderr)
    if not args.no_browser:
        webbrowser.open(url)
    stopped = threading.Event()
    try:
        stopped.wait()
    except KeyboardInterrupt:
        pass
    finally:
        server.stop()
    return 0

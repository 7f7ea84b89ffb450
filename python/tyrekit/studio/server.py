"""The studio's local server: one Panel application, a page and a :class:`tyrekit.studio.session.Session` per
browser tab (docs/studio.md#server).

The files named on the command line are read once, here, and opened in every new tab; after that the server
reads nothing but what a page uploads. It listens on 127.0.0.1 unless told otherwise.
"""

from __future__ import annotations

import os
import socket
from pathlib import Path
from typing import Any, Optional, Sequence, Tuple

from tyrekit.io.dataset import PathLike

LOCAL = "127.0.0.1"
"""The address the studio listens on by default."""
TITLE = "tyrekit studio"


def free_port(host: str = LOCAL) -> int:
    """A TCP port nothing listens on now.

    Parameters
    ----------
    host : str
        The address to bind.

    Returns
    -------
    int
        The port.
    """
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind((host, 0))
        return int(s.getsockname()[1])


def read_files(paths: Sequence[PathLike]) -> Tuple[Tuple[str, bytes], ...]:
    """The files named on the command line, as (name, contents) for every new tab to open.

    Parameters
    ----------
    paths : sequence of str or os.PathLike
        The files.

    Returns
    -------
    tuple of (str, bytes)
        Their base names and bytes.

    Raises
    ------
    OSError
        If a file cannot be read.
    """
    return tuple((os.path.basename(os.fspath(p)), Path(p).read_bytes()) for p in paths)


def start(files: Sequence[Tuple[str, bytes]] = (), host: str = LOCAL, port: Optional[int] = None) -> Tuple[str, Any]:
    """Start the studio's server in a thread of its own.

    Parameters
    ----------
    files : sequence of (str, bytes)
        Files every new tab opens (:func:`read_files`).
    host : str
        The address to listen on.
    port : int, optional
        The port; default a free one.

    Returns
    -------
    url : str
        The page's address.
    server : object
        The server's thread; ``server.stop()`` stops it.
    """
    import panel as pn

    from tyrekit.studio.app import page

    pn.extension("tabulator")
    port = port or free_port(host)
    origins = [f"{host}:{port}"] + ([f"localhost:{port}"] if host == LOCAL else [])
    thread = pn.serve(
        {"/": page(files)},
        address=host,
        port=port,
        websocket_origin=origins,
        show=False,
        threaded=True,
        verbose=False,
        title=TITLE,
    )
    return f"http://{host}:{port}/", thread

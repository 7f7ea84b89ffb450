"""tyrekit studio: a browser app to look at measured data, fit it and explore the tyre (docs/studio.md).

``tyrekit studio [FILES ...]`` starts it; it needs the ``studio`` extra (``python -m pip install
"tyrekit[studio]"``: Panel and Bokeh). :mod:`tyrekit.studio.session` holds what a tab holds and does the work,
:mod:`tyrekit.studio.app` draws it, :mod:`tyrekit.studio.server` serves it on 127.0.0.1.
"""

from __future__ import annotations

from tyrekit.studio.session import FitJob, Message, Session

__all__ = ["FitJob", "Message", "Session"]

"""Synthetic measured data from a known tyre, for testing a fitter and for benchmarks: not fitting itself.

:func:`synthetic_run` (:mod:`tyrekit.synthetic.flat_track`) steps a tyre through the protocol of a flat-track
rig, with noise and a slow drift, as a :class:`tyrekit.io.Dataset`; :func:`rig_cornering` and
:func:`rig_drive_brake` (:mod:`tyrekit.synthetic.rig`) record a Calspan TTC cornering and drive/brake run with
the artefacts of real rig files, as a :class:`tyrekit.io.TtcRun` the TTC writers write (docs/fitting.md#rig-data),
of :func:`fs_tyre` by default in ``tyrekit example-data``.
"""

from __future__ import annotations

from tyrekit.synthetic.flat_track import synthetic_run
from tyrekit.synthetic.rig import fs_tyre, rig_cornering, rig_drive_brake

__all__ = ["fs_tyre", "rig_cornering", "rig_drive_brake", "synthetic_run"]

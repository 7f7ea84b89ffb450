"""The studio's page, built with Panel over a :class:`tyrekit.studio.session.Session` (docs/studio.md#page).

One :class:`Studio` per browser tab: the Data, Fit and Explore panels, every plot a Bokeh figure whose data
sources are replaced when the session changes. The session does the work; this module only lays it out and
forwards what the user does.
"""

from __future__ import annotations

import io
import math
from typing import Any, Callable, Dict, List, Sequence, Tuple

import numpy as np
import panel as pn
from bokeh.events import Tap
from bokeh.models import ColumnDataSource, LinearColorMapper
from bokeh.palettes import Category10_10
from bokeh.plotting import figure

from tyrekit import OUTPUT_NAMES, OUTPUT_UNITS
from tyrekit.checks import check
from tyrekit.fit.condition import levels_text
from tyrekit.fit.stages import STAGE_NAMES
from tyrekit.studio.session import BLOCK_CHANNELS, DATA_SUFFIXES, INPUTS, TYRE_SUFFIXES, Message, Session

TIME_CHANNELS: Tuple[Tuple[str, str, float], ...] = (
    ("fz", "F_z [N]", 1.0),
    ("alpha", "slip angle [deg]", 180.0 / math.pi),
    ("kappa", "slip ratio [-]", 1.0),
    ("gamma", "camber [deg]", 180.0 / math.pi),
    ("p", "pressure [kPa]", 1e-3),
    ("vx", "speed [km/h]", 3.6),
)
"""The channels of the time view: (Dataset channel, axis label, factor from SI)."""
LEFT_OUT_COLOUR = "#cccccc"
"""The colour of the samples of a block left out, in the time view."""
TIME_POINTS = 8_000
"""The most samples the time view and the measured points of each view draw (an even subset of more): the page
opens in about the time of an empty Panel page plus a second (docs/studio.md#speed)."""
LOAD_FACTORS = (0.5, 1.0, 1.5)
"""The loads of the model curves, as multiples of FNOMIN."""
ELLIPSE_ALPHAS_DEG = (2.0, 4.0, 8.0)
"""Slip angles of the friction ellipse's slip-ratio sweeps [deg]."""
CURVES: Tuple[Tuple[str, str, str, str], ...] = (
    ("fy", "alpha", "F_y [N] against slip angle", "slip angle [deg]"),
    ("mz", "alpha", "M_z [N m] against slip angle", "slip angle [deg]"),
    ("fx", "kappa", "F_x [N] against slip ratio", "slip ratio [-]"),
)
"""The model views: (output, slip, title, x label)."""
OVERLAYS = 4
"""The most other tyres drawn beside the edited one in each model view."""
FILTERS: Tuple[Tuple[str, str], ...] = (("fz", "load [N]"), ("gamma_deg", "camber [deg]"), ("p_kpa", "pressure [kPa]"))
"""The nominal conditions the blocks view filters by: (column of :meth:`Session.blocks`, label)."""
ANY = "any"


class Studio:
    """The page of one tab.

    Parameters
    ----------
    session : Session
        Its state.
    """

    def __init__(self, session: Session) -> None:
        self.session = session
        self.alerts = pn.Column(sizing_mode="stretch_width")
        self.upload = pn.widgets.FileInput(accept=",".join(DATA_SUFFIXES + TYRE_SUFFIXES), multiple=True)
        self.upload.param.watch(self._uploaded, "value")
        self.files = pn.widgets.Tabulator(_frame([]), disabled=True, show_index=False, sizing_mode="stretch_width")
        self.refused = pn.widgets.Tabulator(_frame([]), disabled=True, show_index=False, sizing_mode="stretch_width")
        self.levels = pn.widgets.Tabulator(_frame([]), disabled=True, show_index=False, sizing_mode="stretch_width")
        self.leave_out = pn.widgets.MultiChoice(label="blocks left out of the fit and the views", options=[])
        self.leave_out.param.watch(self._left_out, "value")
        self.time_sources = {
            c: ColumnDataSource({"x": [], "y": [], "colour": [], "block": []}) for c, _, _ in TIME_CHANNELS
        }
        self.stages = pn.widgets.CheckButtonGroup(label="stages", options=list(STAGE_NAMES), value=list(STAGE_NAMES))
        self.from_edited = pn.widgets.Checkbox(label="start from the tyre in Explore", value=False)
        self.fixed = pn.widgets.MultiChoice(
            label="parameters kept at the start's value (not fitted)", options=sorted(self.session.tyre.params)
        )
        self.compare_with = pn.widgets.MultiChoice(label="measure beside the fit (property files opened)", options=[])
        self.report_download = pn.widgets.FileDownload(
            callback=self._report_file, filename="fit-report.pdf", label="Download the report (PDF)", disabled=True
        )
        self.run_button = pn.widgets.Button(label="Run fit", color="primary")
        self.run_button.on_click(self._run_fit)
        self.cancel_button = pn.widgets.Button(label="Cancel", color="warning", disabled=True)
        self.cancel_button.on_click(lambda _: self.session.cancel_fit())
        self.progress = pn.pane.Markdown("no fit yet", sizing_mode="stretch_width")
        self.rms = pn.widgets.Tabulator(_frame([]), disabled=True, show_index=False, sizing_mode="stretch_width")
        self.fit_notes = pn.pane.Markdown("", sizing_mode="stretch_width")
        self.key = pn.widgets.AutocompleteInput(
            label="parameter", options=sorted(self.session.tyre.params), case_sensitive=False, min_characters=1
        )
        self.value = pn.widgets.TextInput(label="value", placeholder="a number")
        self.slider = pn.widgets.FloatSlider(label="or drag", start=0.0, end=1.0, step=0.01, value=0.5, disabled=True)
        self.key.param.watch(self._picked, ["value", "value_input"])
        self.slider.param.watch(self._dragged, "value_throttled")
        set_button = pn.widgets.Button(label="Set", color="primary")
        set_button.on_click(self._typed)
        undo_button = pn.widgets.Button(label="Undo")
        undo_button.on_click(self._undo)
        reset_button = pn.widgets.Button(label="Reset to the fitted or opened values")
        reset_button.on_click(self._reset)
        self.tyre_title = pn.pane.Markdown("", sizing_mode="stretch_width")
        self.conditions = pn.pane.Markdown("", sizing_mode="stretch_width")
        self.parameters = pn.widgets.Tabulator(
            _frame([]), disabled=True, show_index=False, pagination="local", page_size=15, sizing_mode="stretch_width"
        )
        self.order: List[str] = []
        """The parameters in the order of the table's rows: those changed first."""
        self.curve_sources = {
            (o, s): [ColumnDataSource({"x": [], "y": []}) for _ in LOAD_FACTORS] for o, s, _, _ in CURVES
        }
        self.measured_sources = {(o, s): ColumnDataSource({"x": [], "y": []}) for o, s, _, _ in CURVES}
        self.ellipse_sources = [ColumnDataSource({"x": [], "y": []}) for _ in ELLIPSE_ALPHAS_DEG]
        self.mz_fx_sources = [ColumnDataSource({"x": [], "y": []}) for _ in ELLIPSE_ALPHAS_DEG]
        download = pn.widgets.FileDownload(callback=self._tir_file, filename="tyrekit.tir", label="Download .tir")
        sheet = pn.widgets.FileDownload(
            callback=self._datasheet_file, filename="datasheet.pdf", label="Download the datasheet (PDF)"
        )
        self.overlay = pn.widgets.MultiChoice(
            label="other tyres, drawn dashed at FNOMIN", options=[], max_items=OVERLAYS
        )
        self.overlay.param.watch(lambda _: self.refresh_tyre(), "value")
        self.overlay_sources = {
            (o, s): [ColumnDataSource({"x": [], "y": []}) for _ in range(OVERLAYS)] for o, s, _, _ in CURVES
        }
        self.any_input = pn.widgets.Select(label="input", options=list(INPUTS), value="alpha", width=110)
        self.any_output = pn.widgets.Select(label="output", options=list(OUTPUT_NAMES), value="fy", width=110)
        for widget in (self.any_input, self.any_output):
            widget.param.watch(lambda _: self._draw_any(), "value")
        self.any_sources = [ColumnDataSource({"x": [], "y": []}) for _ in range(1 + OVERLAYS)]
        self.any_figure = figure(title="any output against any input", height=300, width=380)
        for source, colour, dash in zip(self.any_sources, Category10_10, ["solid"] + ["dashed"] * OVERLAYS):
            self.any_figure.line("x", "y", source=source, color=colour, line_width=2, line_dash=dash)
        self.filters = {
            column: pn.widgets.Select(label=label, options=[ANY], value=ANY, width=140) for column, label in FILTERS
        }
        for widget in self.filters.values():
            widget.param.watch(lambda _: self._list_blocks(), "value")
        self.block_choice = pn.widgets.Select(label="block", options=[], width=420)
        self.block_choice.param.watch(lambda _: self._draw_block(), "value")
        self.block_title = pn.pane.Markdown("", sizing_mode="stretch_width")
        self.block_sources = {
            c: (ColumnDataSource({"x": [], "y": []}), ColumnDataSource({"x": [], "y": []})) for c in BLOCK_CHANNELS
        }
        self.block_figures = [
            figure(title=f"{c}: measured (points), model (line)", height=280, width=420, toolbar_location="right")
            for c in BLOCK_CHANNELS
        ]
        for fig, c in zip(self.block_figures, BLOCK_CHANNELS):
            measured, model = self.block_sources[c]
            fig.scatter("x", "y", source=measured, color="#888888", size=3)
            fig.line("x", "y", source=model, color=Category10_10[0], line_width=2)
        self.check_table = pn.widgets.Tabulator(
            _frame([]), disabled=True, show_index=False, sizing_mode="stretch_width"
        )
        self.layout = pn.Column(
            pn.pane.Markdown("# tyrekit studio", margin=(0, 10)),
            self.alerts,
            pn.Tabs(
                ("Data", self._data_panel()),
                (
                    "Fit",
                    pn.Column(
                        pn.Row(self.stages),
                        pn.Row(self.from_edited, self.compare_with, self.fixed),
                        pn.Row(self.run_button, self.cancel_button, self.report_download),
                        self.progress,
                        self.rms,
                        self.fit_notes,
                    ),
                ),
                (
                    "Explore",
                    pn.Column(
                        self.tyre_title,
                        self.conditions,
                        pn.Row(self.key, self.value, set_button, undo_button, reset_button),
                        self.slider,
                        pn.Row(self.overlay, download, sheet),
                        pn.FlexBox(
                            *self._curve_figures(),
                            pn.pane.Bokeh(self.any_figure),
                            pn.Column(
                                self.any_input,
                                self.any_output,
                                pn.pane.Markdown(
                                    "Any output against any input: the edited tyre (solid) and the other tyres "
                                    "chosen (dashed) at FNOMIN, zero slip and camber, NOMPRES and LONGVL.",
                                    width=200,
                                ),
                            ),
                            sizing_mode="stretch_width",
                        ),
                        self.parameters,
                    ),
                ),
                (
                    "Blocks",
                    pn.Column(
                        pn.pane.Markdown("Measured against the edited tyre, one condition block at a time:"),
                        pn.Row(*self.filters.values(), self.block_choice),
                        self.block_title,
                        pn.Row(*[pn.pane.Bokeh(f) for f in self.block_figures]),
                    ),
                ),
                (
                    "Check",
                    pn.Column(
                        pn.pane.Markdown(
                            "The Magic Formula's conditions (C > 0, mu > 0, E <= 1, K_xkappa > 0, ...) over each "
                            "tyre's own load and camber range (FZMIN .. FZMAX, CAMMIN .. CAMMAX):"
                        ),
                        self.check_table,
                    ),
                ),
                dynamic=True,
            ),
            sizing_mode="stretch_width",
        )
        self.refresh_data()
        self.refresh_tyre()

    # -- panels ------------------------------------------------------------------------------------------------

    def _data_panel(self) -> pn.Column:
        plots: List[Any] = []
        colours = LinearColorMapper(palette=list(Category10_10) + [LEFT_OUT_COLOUR], low=-0.5, high=10.5)
        for channel, label, _ in TIME_CHANNELS:
            fig = figure(height=120, sizing_mode="stretch_width", toolbar_location=None, y_axis_label=label)
            fig.scatter(
                "x", "y", source=self.time_sources[channel], color={"field": "colour", "transform": colours}, size=2
            )
            fig.on_event(Tap, self._tapped)
            if plots:
                fig.x_range = plots[0].x_range
            plots.append(fig)
        plots[-1].xaxis.axis_label = "time [s]"
        return pn.Column(
            pn.pane.Markdown("Open measurement files (.mat, .dat, .tdx, .csv) and property files (.tir):"),
            self.upload,
            pn.pane.Markdown("### Files"),
            self.files,
            pn.pane.Markdown("### Channels refused"),
            self.refused,
            pn.pane.Markdown("### Levels found"),
            self.levels,
            self.leave_out,
            pn.pane.Markdown(
                "### Conditions against time, coloured by block (click a block to leave it out, again to take it "
                "back; grey: left out)"
            ),
            pn.Column(*[pn.pane.Bokeh(p, sizing_mode="stretch_width") for p in plots], sizing_mode="stretch_width"),
        )

    def _curve_figures(self) -> List[pn.pane.Bokeh]:
        panes = []
        for output, sweep, title, x_label in CURVES:
            fig = figure(title=title, height=300, width=380, x_axis_label=x_label, toolbar_location="right")
            fig.scatter("x", "y", source=self.measured_sources[output, sweep], color="#bbbbbb", size=2)
            for source, colour, factor in zip(self.curve_sources[output, sweep], Category10_10, LOAD_FACTORS):
                fig.line("x", "y", source=source, color=colour, line_width=2, legend_label=f"{factor:g} FNOMIN")
            for source, colour in zip(self.overlay_sources[output, sweep], Category10_10[len(LOAD_FACTORS) :]):
                fig.line("x", "y", source=source, color=colour, line_width=2, line_dash="dashed")
            fig.legend.location = "top_left"
            panes.append(pn.pane.Bokeh(fig))
        fig = figure(title="F_x against F_y, slip-ratio sweeps", height=300, width=380, x_axis_label="F_y [N]")
        for source, colour, alpha in zip(self.ellipse_sources, Category10_10, ELLIPSE_ALPHAS_DEG):
            fig.line("x", "y", source=source, color=colour, line_width=2, legend_label=f"alpha {alpha:g} deg")
        panes.append(pn.pane.Bokeh(fig))
        fig = figure(title="M_z against F_x, slip-ratio sweeps", height=300, width=380, x_axis_label="F_x [N]")
        for source, colour, alpha in zip(self.mz_fx_sources, Category10_10, ELLIPSE_ALPHAS_DEG):
            fig.line("x", "y", source=source, color=colour, line_width=2, legend_label=f"alpha {alpha:g} deg")
        fig.yaxis.axis_label = "M_z [N m]"
        panes.append(pn.pane.Bokeh(fig))
        return panes

    # -- refreshing ------------------------------------------------------------------------------------------

    def refresh_data(self) -> None:
        """Redraw the Data panel from the session."""
        s = self.session
        self.files.value = _frame(
            [
                {"file": name, "samples": len(d), "channels": ", ".join(d.names), "tyre": d.tyre_id}
                for name, d in s.data.items()
            ]
            + [
                {"file": name, "samples": 0, "channels": "property file", "tyre": t.format}
                for name, t in s.tyres.items()
            ]
        )
        self.refused.value = _frame(
            [{"file": r.source, "channel": r.channel, "why": r.reason} for d in s.data.values() for r in d.refused]
        )
        data = s.conditioned()
        self.levels.value = _frame(
            [
                {
                    "file": level.source,
                    "channel": level.channel,
                    "levels": levels_text(level.channel, np.array(level.levels)),
                }
                for level in (data.levels if data is not None else ())
            ]
        )
        blocks = s.blocks()
        self.leave_out.options = [str(b["block"]) for b in blocks]
        names = list(s.tyres)
        self.compare_with.options = names
        self.overlay.options = names
        for column, widget in self.filters.items():
            widget.options = [ANY] + [f"{v:g}" for v in sorted({float(b[column]) for b in blocks})]
        self._list_blocks()
        if data is not None:
            step = max(1, len(data) // TIME_POINTS)
            part = data.select(np.arange(0, len(data), step))
            t = part["t"] if "t" in part else np.arange(len(part), dtype=float)
            left_out = np.isin(part["block"], sorted(s.excluded))
            colour = np.where(left_out, 10.0, np.mod(part["block"], 10.0))
            for channel, _, factor in TIME_CHANNELS:
                values = part.get(channel, np.nan) * factor
                _replace(self.time_sources[channel], {"x": t, "y": values, "colour": colour, "block": part["block"]})
        self._measured()
        self.show_messages()

    def refresh_tyre(self, edited: str = "") -> None:
        """Redraw the Explore panel's curves from the edited tyre, and its parameter table (the parameters changed
        first): the row of ``edited`` alone when the rows keep their order, else all of it.

        Parameters
        ----------
        edited : str
            The parameter just edited; "" after anything else (a tyre opened or fitted, undo, reset).
        """
        with pn.io.hold():
            self._redraw_tyre(edited)

    def _redraw_tyre(self, edited: str) -> None:
        s = self.session
        tyre = s.tyre
        fnomin = tyre.params["FNOMIN"]
        loads = [f * fnomin for f in LOAD_FACTORS]
        for output, sweep, _, _ in CURVES:
            slip, curves = s.curves(sweep, output, loads)
            x = np.degrees(slip) if sweep == "alpha" else slip
            for source, values in zip(self.curve_sources[output, sweep], curves):
                _replace(source, {"x": x, "y": values})
        others = [s.tyres[name] for name in self.overlay.value if name in s.tyres]
        for output, sweep, _, _ in CURVES:
            for i, source in enumerate(self.overlay_sources[output, sweep]):
                if i < len(others):
                    slip, (values,) = s.curves(sweep, output, [others[i].params["FNOMIN"]], others[i])
                    _replace(source, {"x": np.degrees(slip) if sweep == "alpha" else slip, "y": values})
                else:
                    _replace(source, {"x": [], "y": []})
        self._draw_any()
        checks = _frame(s.checks())
        if not checks.equals(self.check_table.value):
            self.check_table.value = checks
        self._draw_block()
        kappa = np.linspace(-0.3, 0.3, 200)
        for ellipse, mz_fx, alpha in zip(self.ellipse_sources, self.mz_fx_sources, ELLIPSE_ALPHAS_DEG):
            out = tyre.steady_state(
                fnomin, kappa=kappa, alpha=math.radians(alpha), outputs=("fx", "fy", "mz"), limits=False
            )
            _replace(ellipse, {"x": out.fy, "y": out.fx})
            _replace(mz_fx, {"x": out.fx, "y": out.mz})
        self.tyre_title.object = f"### {s.tyre_name}: {tyre.format}, FNOMIN {fnomin:g} N, {len(s.history)} edit(s)"
        failures = check(tyre)
        self.conditions.object = (
            f"**Magic Formula conditions broken** over F_z {tyre.params['FZMIN']:g} .. {tyre.params['FZMAX']:g} N: "
            + "; ".join(str(f) for f in failures)
            if failures
            else "Every Magic Formula condition holds over the file's load and camber range."
        )
        changed = sorted(k for k in tyre.params if tyre.params[k] != s.reference.params[k])
        keys = changed + sorted(set(tyre.params) - set(changed))
        if edited and keys == self.order:
            row = keys.index(edited)
            self.parameters.patch({"value": [(row, tyre.params[edited])]})
            return
        self.order = keys
        rows = [
            {
                "parameter": k,
                "value": tyre.params[k],
                "opened or fitted": s.reference.params[k],
            }
            for k in keys
        ]
        self.parameters.value = _frame(rows)

    def _measured(self) -> None:
        data = self.session.kept()
        for (output, sweep), source in self.measured_sources.items():
            if data is None or output not in data or sweep not in data:
                _replace(source, {"x": [], "y": []})
                continue
            part = data.select(np.arange(0, len(data), max(1, len(data) // TIME_POINTS)))
            x = np.degrees(part[sweep]) if sweep == "alpha" else part[sweep]
            _replace(source, {"x": x, "y": part[output]})

    def _draw_any(self) -> None:
        """The chosen output against the chosen input, for the edited tyre and the tyres drawn beside it."""
        s = self.session
        tyres = [s.tyre] + [s.tyres[name] for name in self.overlay.value if name in s.tyres]
        for i, source in enumerate(self.any_sources):
            if i < len(tyres):
                x, y = s.view(self.any_input.value, self.any_output.value, tyres[i])
                _replace(source, {"x": x, "y": y})
            else:
                _replace(source, {"x": [], "y": []})
        label = INPUTS[self.any_input.value][0]
        self.any_figure.xaxis.axis_label = label
        unit = OUTPUT_UNITS[OUTPUT_NAMES.index(self.any_output.value)]
        self.any_figure.yaxis.axis_label = f"{self.any_output.value} [{unit}]"

    def _list_blocks(self) -> None:
        """List the blocks whose nominal conditions pass the filters (kept ones only)."""
        chosen = {c: w.value for c, w in self.filters.items() if w.value != ANY}
        rows = [
            b for b in self.session.blocks() if b["kept"] and all(f"{float(b[c]):g}" == v for c, v in chosen.items())
        ]
        labels = {
            f"{b['block']}: {b['file']}, {b['fz']:g} N, {b['gamma_deg']:g} deg, {b['p_kpa']:g} kPa, "
            f"{b['samples']} samples": b["block"]
            for b in rows
        }
        self.block_choice.options = labels
        if labels and self.block_choice.value not in labels.values():
            self.block_choice.value = next(iter(labels.values()))
        self._draw_block()

    def _draw_block(self) -> None:
        number = self.block_choice.value
        if number is None or not self.block_choice.options:
            for measured, model in self.block_sources.values():
                _replace(measured, {"x": [], "y": []})
                _replace(model, {"x": [], "y": []})
            self.block_title.object = "no block (open a measurement file, or loosen the filters)"
            return
        sweep, slip, channels = self.session.block(int(number))
        x = np.degrees(slip) if sweep == "alpha" else slip
        order = np.argsort(x, kind="stable")
        label = "slip angle [deg]" if sweep == "alpha" else "slip ratio [-]"
        for fig, c in zip(self.block_figures, BLOCK_CHANNELS):
            measured, model = self.block_sources[c]
            fig.xaxis.axis_label = label
            if c in channels:
                _replace(measured, {"x": x, "y": channels[c][0]})
                _replace(model, {"x": x[order], "y": channels[c][1][order]})
            else:
                _replace(measured, {"x": [], "y": []})
                _replace(model, {"x": [], "y": []})
        errors = [f"{c} RMS {float(np.sqrt(np.nanmean((m - d) ** 2))):.4g}" for c, (d, m) in channels.items()]
        self.block_title.object = f"**block {number}**, {sweep} sweep, {len(x)} samples: " + ", ".join(errors)

    def show_messages(self) -> None:
        """Show the session's last messages, errors first."""
        alerts = {"error": "danger", "warning": "warning", "info": "light"}
        recent = self.session.messages[-6:]
        self.alerts.objects = [
            pn.pane.Alert(m.text, alert_type=alerts[m.level], margin=(2, 10)) for m in sorted(recent, key=_urgency)
        ]

    # -- what the user does ----------------------------------------------------------------------------------

    def _uploaded(self, event: Any) -> None:
        values = event.new if isinstance(event.new, list) else [event.new]
        names = self.upload.filename if isinstance(self.upload.filename, list) else [self.upload.filename]
        for name, content in zip(names, values):
            if content is not None:
                self.session.open(str(name), bytes(content))
        self.refresh_data()
        self.refresh_tyre()

    def _tapped(self, event: Any) -> None:
        """A click in the time view: the block drawn nearest in time is left out, or taken back if it was."""
        source = self.time_sources[TIME_CHANNELS[0][0]]
        times = np.asarray(source.data["x"], dtype=float)
        if times.size == 0 or event.x is None:
            return
        block = str(int(np.asarray(source.data["block"])[int(np.argmin(np.abs(times - float(event.x))))]))
        chosen = list(self.leave_out.value)
        self.leave_out.value = [b for b in chosen if b != block] if block in chosen else chosen + [block]

    def _left_out(self, event: Any) -> None:
        self.session.exclude([int(b) for b in event.new])
        self.refresh_data()

    def _picked(self, event: Any) -> None:
        key = str(event.new or "").upper()
        if key not in self.session.tyre.params:
            self.slider.disabled = True
            return
        value = self.session.tyre.params[key]
        self.value.value = f"{value:.10g}"
        low, high = slider_range(key, value)
        self.slider.param.update(start=low, end=high, step=(high - low) / 200, value=value, disabled=False)

    def _typed(self, _: Any) -> None:
        self._set(self.key.value_input or self.key.value, self.value.value_input or self.value.value)

    def _dragged(self, event: Any) -> None:
        self._set(self.key.value, event.new)

    def _set(self, key: Any, value: Any) -> None:
        try:
            if not key or value is None or str(value).strip() == "":
                raise ValueError("choose a parameter and a value")
            try:
                number = float(value)
            except ValueError:
                raise ValueError(f"{value!r} is not a number") from None
            self.session.set_parameter(str(key), number)
        except ValueError as e:
            self.session.messages.append(Message("error", str(e)))
            self.show_messages()
            return
        self.refresh_tyre(str(key).strip().upper())

    def _undo(self, _: Any) -> None:
        self.session.undo()
        self.refresh_tyre()

    def _reset(self, _: Any) -> None:
        self.session.reset()
        self.refresh_tyre()

    def _run_fit(self, _: Any) -> None:
        try:
            self.session.start_fit(
                self.stages.value, self.from_edited.value, self.compare_with.value, fixed=self.fixed.value
            )
        except ValueError as e:
            self.session.messages.append(Message("error", f"fit: {e}"))
            self.show_messages()
            return
        self.run_button.disabled, self.cancel_button.disabled = True, False
        self.watcher = pn.state.add_periodic_callback(self._watch_fit, period=300)

    def _watch_fit(self) -> None:
        job = self.session.job
        if job is None:
            return
        cost = f", cost {job.cost:.4g}" if math.isfinite(job.cost) else ""
        self.progress.object = f"**{job.state}**: stage {job.stage or '-'}, iteration {job.iteration}{cost}, " + (
            f"{job.seconds:.1f} s"
        )
        if job.state == "running":
            return
        self.watcher.stop()
        self.run_button.disabled, self.cancel_button.disabled = False, True
        if job.state == "failed":
            self.session.messages.append(Message("error", f"fit failed: {job.error}"))
        result = job.result
        if result is not None:
            report = result.report  # type: ignore[attr-defined]
            rows = report.summary_rows()
            self.rms.value = _frame([dict(zip(rows[0], r)) for r in rows[1:]])
            notes = [f"- warning: {w}" for w in job.warnings] + [f"- {n}" for n in report.notes[:40]]
            self.fit_notes.object = "\n".join(notes)
            self.report_download.disabled = False
            self.refresh_data()
        self.refresh_tyre()
        self.show_messages()

    def _tir_file(self) -> io.StringIO:
        return io.StringIO(self.session.tir_text())

    def _report_file(self) -> io.BytesIO:
        return io.BytesIO(self.session.report_pdf())

    def _datasheet_file(self) -> io.BytesIO:
        return io.BytesIO(self.session.datasheet_pdf())


def slider_range(key: str, value: float) -> Tuple[float, float]:
    """The slider's span for a parameter: its physical range where the fitter bounds it
    (:data:`tyrekit.fit.stages.BOUNDS`, the unbounded side taken as the value +- max(|value|, 1)), else the value
    +- max(|value|, 1); always holding the value.

    Parameters
    ----------
    key : str
        The .tir key.
    value : float
        Its value now.

    Returns
    -------
    (float, float)
        low, high.
    """
    from tyrekit.fit.stages import BOUNDS

    span = max(abs(value), 1.0)
    low, high = BOUNDS.get(key, (-math.inf, math.inf))
    low = min(low if math.isfinite(low) else value - span, value)
    high = max(high if math.isfinite(high) else value + span, value)
    return (low, high) if high > low else (value - span, value + span)


def _replace(source: ColumnDataSource, data: Dict[str, Any]) -> None:
    """Replace a data source's columns from a callback of the page, as Panel changes its own Bokeh models: with the
    document's events sent by Panel (a Bokeh model changed outside the document's lock is refused). An empty source
    left empty sends nothing."""
    if all(len(v) == 0 for v in data.values()) and all(len(v) == 0 for v in source.data.values()):
        return
    with pn.io.unlocked():
        source.data = data


def _urgency(message: Message) -> int:
    return {"error": 0, "warning": 1}.get(message.level, 2)


def _frame(rows: List[Dict[str, Any]]) -> Any:
    """A pandas DataFrame of the rows (Tabulator's value); one empty column without rows."""
    import pandas as pd

    return pd.DataFrame(rows) if rows else pd.DataFrame({"": []})


def page(preloaded: Sequence[Tuple[str, bytes]]) -> Callable[[], pn.viewable.Viewable]:
    """The function the server calls for each new tab: a fresh session with the preloaded files opened.

    Parameters
    ----------
    preloaded : sequence of (str, bytes)
        Files named on the command line: (name, contents).

    Returns
    -------
    callable
        Builds the page of a new tab.
    """

    def build() -> pn.viewable.Viewable:
        session = Session()
        for name, content in preloaded:
            session.open(name, content)
        studio = Studio(session)
        pn.state.on_session_destroyed(lambda _: session.cancel_fit())
        return studio.layout

    return build

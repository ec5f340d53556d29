"""Timing checks: the relative time offset of two channels against a known relation."""

from __future__ import annotations

import numpy as np

from fqcheck import freqresp
from fqcheck.data import Finding
from fqcheck.errors import FqcheckError
from fqcheck.pipeline.campaign import Data
from fqcheck.pipeline.responses import check_windows
from fqcheck.report.results import TimingCheckResult
from fqcheck.spec import Spec
from fqcheck.spec.schema import FileDataset, TimingCheck, TransferFunctionSpec

#: |phase intercept| (deg) beyond which the declared relation looks wrong; a derivative
#: or an integral too many is 90 deg, so half of that separates them.
RELATION_INTERCEPT_DEG = 45.0


def check_timing(spec: Spec, data: Data
                 ) -> tuple[tuple[TimingCheckResult, ...], tuple[Finding, ...]]:
    """Each timing check: the offset, its finding (a warning beyond tolerance + 2 sigma),
    and a second finding when the phase intercept says the relation is not the right one."""
    results: list[TimingCheckResult] = []
    findings: list[Finding] = []
    for i, tc in enumerate(spec.timing_checks):
        result = _timing_check(spec, data, i)
        results.append(result)
        findings.append(_timing_finding(tc, result))
        relation = _relation_finding(tc, result)
        if relation is not None:
            findings.append(relation)
    return tuple(results), tuple(findings)


def wrapped_deg(phase_deg: float) -> float:
    """A phase in (-180, 180] deg."""
    w = (phase_deg + 180.0) % 360.0 - 180.0
    return 180.0 if w == -180.0 else w


def _relation_finding(tc: TimingCheck, r: TimingCheckResult) -> Finding | None:
    """The relation is right when H / H_ref has zero phase at zero frequency: the line
    phi = phi_0 - omega tau then has phi_0 = 0. A free phi_0 keeps the offset estimate
    valid whatever the relation, but phi_0 near +-90 deg means a derivative or an
    integral too many, near 180 deg a sign reversal."""
    phi0 = wrapped_deg(r.offset.phase0_deg)
    if abs(phi0) <= RELATION_INTERCEPT_DEG:
        return None
    stem = (f"the phase of {tc.output} against {_reference_name(tc)} extrapolates to "
            f"{phi0:+.0f} deg at zero frequency (relation {r.relation!r})")
    if abs(phi0) >= 180.0 - RELATION_INTERCEPT_DEG:
        return Finding(tc.id, "timing_relation", "info",
                       f"{stem}: the two channels have opposite signs; the offset stands")
    more = "derivative" if phi0 > 0 else "integral"
    return Finding(tc.id, "timing_relation", "warning",
                   f"{stem}: {tc.output} looks like the {more} of what the relation expects; "
                   "check the relation (same, derivative, integral) and the units before "
                   "using the offset")


def _relation_text(tc: TimingCheck) -> str:
    if isinstance(tc.relation, TransferFunctionSpec):
        m = tc.reference
        text = f"num {list(m.num)}, den {list(m.den)}"
        return text + (f", delay {m.delay_s:g} s" if m.delay_s else "")
    return tc.relation


def _reference_name(tc: TimingCheck) -> str:
    """How the finding names the reference signal built from the input."""
    if tc.relation == "same":
        return tc.input
    if tc.relation == "derivative":
        return f"d({tc.input})/dt"
    if tc.relation == "integral":
        return f"the integral of {tc.input}"
    return f"{tc.input} through the reference relation"


def _timing_check(spec: Spec, data: Data, index: int) -> TimingCheckResult:
    tc = spec.timing_checks[index]
    key = f"timing_checks[{index}]"
    h = data.histories[tc.dataset]
    g = spec.settings.omega
    longest = max(b - a for a, b in h.segments) / h.sample_rate_hz
    check_windows(spec, f"{key}.windows", tc.windows, h, longest)
    threshold = (tc.coherence_threshold if tc.coherence_threshold is not None
                 else spec.settings.coherence_threshold)
    try:
        lo, hi = freqresp.default_band(h.sample_rate_hz, h.duration_s, longest)
    except FqcheckError as err:
        raise spec.error(err.message, f"{key}.dataset", err.hint, type(err)) from err
    lo, hi = max(lo, g.min), min(hi, g.max)
    if tc.band is not None:
        if not (tc.band[0] < hi and tc.band[1] > lo):
            raise spec.error(f"band {tc.band[0]:g}-{tc.band[1]:g} rad/s lies outside what the "
                             f"data support ({lo:.3g}-{hi:.3g} rad/s)", f"{key}.band")
        lo, hi = max(lo, tc.band[0]), min(hi, tc.band[1])
    n = int(np.ceil(g.points_per_decade * np.log10(hi / lo))) + 1
    omega = freqresp.log_grid(lo, hi, max(n, 3))
    try:
        fr = freqresp.identify(h, tc.input, tc.output, omega=omega, windows_s=tc.windows,
                               name=tc.id)
        ref = freqresp.model_response(tc.reference, omega, input=tc.input, output=tc.output)
        offset = freqresp.fit_time_offset(fr, ref, (lo, hi), threshold)
    except FqcheckError as err:
        if err.file is not None and err.line is not None:
            raise
        where = {"omega_band": "band", "omega": "band", "model": "relation",
                 "windows_s": "windows", "window_s": "windows"}.get(err.key or "", err.key)
        raise spec.error(err.message, f"{key}.{where}" if where else key, err.hint,
                         type(err)) from err
    ds = spec.datasets[tc.dataset]
    delay = ds.channels[tc.output].delay if isinstance(ds, FileDataset) else None
    in_delay = ds.channels[tc.input].delay if isinstance(ds, FileDataset) else None
    excess = abs(offset.offset_s) - tc.tolerance_s
    return TimingCheckResult(
        id=tc.id, dataset=tc.dataset, input=tc.input, output=tc.output,
        relation=_relation_text(tc), tolerance_s=tc.tolerance_s, offset=offset,
        exceeds=bool(excess > 2.0 * offset.stderr_s),
        output_delay_s=delay,
        suggested_delay_s=None if delay is None else delay + offset.offset_s,
        input_delay_s=in_delay,
        suggested_input_delay_s=None if in_delay is None else in_delay - offset.offset_s)


def _seconds(x: float, decimals: int) -> str:
    return f"{x:.{decimals}f}"


def _now(delay_s: float | None) -> str:
    return f" (now {delay_s:g})" if delay_s else ""


def _timing_finding(tc: TimingCheck, r: TimingCheckResult) -> Finding:
    """One sentence: who lags whom, by how much, over which band, and what to declare."""
    o = r.offset
    # as many decimals as the standard error needs (at least ms)
    dec = max(3, min(6, 1 - int(np.floor(np.log10(o.stderr_s)))) if o.stderr_s > 0 else 3)
    verb = "lags" if o.offset_s >= 0 else "leads"
    band = f"{o.band[0]:.3g}-{o.band[1]:.3g} rad/s"
    text = (f"{tc.output} {verb} {_reference_name(tc)} by {_seconds(abs(o.offset_s), dec)} "
            f"+- {_seconds(o.stderr_s, dec)} s over {band} ({o.n_points} points with "
            f"coherence >= {o.coherence_threshold:g})")
    if not r.exceeds:
        text += (f"; within the tolerance {tc.tolerance_s:g} s (2 sigma)" if tc.tolerance_s
                 else "; consistent with no offset (within 2 sigma)")
        return Finding(tc.id, "time_offset", "info", text)
    text += (f", beyond the tolerance {tc.tolerance_s:g} s by more than 2 sigma"
             if tc.tolerance_s else ", more than 2 sigma from zero")
    if r.suggested_delay_s is not None and r.suggested_input_delay_s is not None:
        text += (f": declare `delay: {_seconds(r.suggested_delay_s, dec)}` on channel "
                 f"{tc.output}{_now(r.output_delay_s)} or `delay: "
                 f"{_seconds(r.suggested_input_delay_s, dec)}` on channel "
                 f"{tc.input}{_now(r.input_delay_s)}, whichever channel is mistimed")
    else:
        text += f": find the skew between {tc.input} and {tc.output}"
    return Finding(tc.id, "time_offset", "warning", text)

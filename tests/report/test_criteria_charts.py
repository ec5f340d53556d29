"""Criteria charts: the drawn Level regions equal the boundary data; they render to SVG."""

from __future__ import annotations

import io

import numpy as np
import pytest

from fqcheck.criteria import CriterionInputs, FrequencyData, Options, default_boundaries, evaluate
from fqcheck.report.criteria_charts import (
    bandwidth_chart,
    cap_chart,
    dropback_chart,
    neal_smith_chart,
    omega_sp_n_alpha_chart,
    phase_rate_chart,
)

B = default_boundaries()
LOES = [
    {"zeta_sp": (0.7, 0.03), "omega_sp": (2.0, 0.1), "inv_T_theta2": (0.9, 0.05),
     "tau": (0.08, 0.01)},
    {"zeta_sp": (0.5, 0.03), "omega_sp": (2.8, 0.1), "inv_T_theta2": (1.1, 0.05),
     "tau": (0.12, 0.01)},
]


def _patch(fig, gid):
    found = [p for p in fig.axes[0].patches if p.get_gid() == gid]
    assert len(found) == 1, gid
    return found[0]


def _svg(fig) -> str:
    buf = io.StringIO()
    fig.savefig(buf, format="svg")
    return buf.getvalue()


@pytest.mark.parametrize("cat", ["A", "B", "C"])
def test_cap_boxes_are_the_boundary_data(cat: str) -> None:
    vs = [evaluate("cap", CriterionInputs(params=p, V_tas_mps=120.0, label=f"cond {i}"),
                   Options(category=cat)) for i, p in enumerate(LOES)]
    fig = cap_chart(vs)
    for n in (1, 2):
        r = _patch(fig, f"cap.{cat}.level_{n}")
        c0, c1 = B.entries[f"cap.{cat}.level_{n}.cap"].value
        z0, z1 = B.entries[f"cap.{cat}.level_{n}.zeta_sp"].value
        assert (r.get_x(), r.get_y()) == pytest.approx((z0, c0))
        assert (r.get_x() + r.get_width(), r.get_y() + r.get_height()) == pytest.approx((z1, c1))
    labels = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert "1: cond 0" in labels and "2: cond 1" in labels  # numbered as on the chart
    assert "UNVERIFIED" not in " ".join(labels)  # every CAP and zeta_sp number is sourced
    # error bars from the stderrs: one errorbar container per condition
    assert len(fig.axes[0].containers) == 2
    assert "<svg" in _svg(fig)


def test_constant_cap_lines() -> None:
    vs = [evaluate("cap", CriterionInputs(params=p, V_tas_mps=120.0)) for p in LOES]
    fig = omega_sp_n_alpha_chart(vs)
    line = next(x for x in fig.axes[0].lines if x.get_gid() == "cap.A.level_1.cap.0")
    na, w = line.get_data()
    assert np.allclose(w, np.sqrt(0.28 * na))


def test_polygon_charts_draw_the_data() -> None:
    resp = []
    for tau in (0.08, 0.14):
        w = np.logspace(-1, 2, 400)
        resp.append(FrequencyData(w, np.exp(-1j * w * tau) / (1j * w), output="theta"))
    bw = [evaluate("bandwidth", CriterionInputs(response=r)) for r in resp]
    fig = bandwidth_chart(bw)
    for n in (1, 2):
        poly = _patch(fig, f"bandwidth.A.level_{n}.region")
        vertices = B.entries[f"bandwidth.A.level_{n}.region"].value
        assert np.allclose(poly.get_xy()[:len(vertices)], vertices)
    assert any("UNVERIFIED" in t.get_text() for t in fig.axes[0].get_legend().get_texts())
    _svg(fig)
    pr = phase_rate_chart([evaluate("phase_rate", CriterionInputs(response=r)) for r in resp])
    assert _patch(pr, "phase_rate.pio.phase_rate").get_height() == 100.0
    db = dropback_chart([evaluate("dropback", CriterionInputs(params=p)) for p in LOES])
    assert np.allclose(_patch(db, "dropback.satisfactory.region").get_xy()[:4],
                       B.entries["dropback.satisfactory.region"].value)
    ns = neal_smith_chart([evaluate("neal_smith", CriterionInputs(params=p)) for p in LOES[:1]])
    vertices = B.entries["neal_smith.level_1.region"].value
    assert np.allclose(_patch(ns, "neal_smith.level_1.region").get_xy()[:len(vertices)], vertices)
    _svg(ns)


def test_charts_skip_unevaluated_verdicts() -> None:
    v = evaluate("cap", CriterionInputs(params={"zeta_sp": 0.7}))
    fig = cap_chart([v])
    assert len(fig.axes[0].containers) == 0

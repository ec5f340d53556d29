"""Nothing knows the answer: no fixed LOES value of an example campaign on measured records
is a number of the generator's truth (``examples/<campaign>/truth.yaml``).

A fixed value is a reference to a result the campaign identifies (``phugoid.<id>.<param>``,
``fits.<id>.<param>``) or a structural zero. The exceptions are the two campaigns whose fixed
values are the seed's stated design: tifs_glt (phugoid and zeros of the GLT design the spec
states) and simona (pole and zero at 100 rad/s, the seed's choice).
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]
STATED_DESIGN = {"tifs_glt", "simona"}
MEASURED = sorted(p.stem for p in (ROOT / "specs").glob("*.yaml")
                  if (ROOT / "examples" / p.stem / "truth.yaml").exists()
                  and p.stem not in STATED_DESIGN)


def numbers(node: object) -> Iterator[float]:
    if isinstance(node, bool):
        return
    if isinstance(node, int | float):
        yield float(node)
    elif isinstance(node, dict):
        for v in node.values():
            yield from numbers(v)
    elif isinstance(node, list):
        for v in node:
            yield from numbers(v)


def copied(spec: dict, truth: list[float]) -> list[str]:
    """Fixed nonzero numbers within 0.5 % of a truth number."""
    out = []
    for fid, fit in (spec.get("fits") or {}).items():
        for k, v in (fit.get("fixed") or {}).items():
            if isinstance(v, bool) or not isinstance(v, int | float) or v == 0:
                continue
            hit = [t for t in truth if t and abs(v - t) <= 0.005 * abs(t)]
            if hit:
                out.append(f"fits.{fid}.fixed.{k} = {v} (truth {hit[0]:.6g})")
    return out


def test_the_measured_campaigns_are_the_expected_ones() -> None:
    assert MEASURED == ["717_certification", "717_column", "717_quick_look",
                        "md11_bare_airframe", "md11_md10_str"]


@pytest.mark.parametrize("campaign", MEASURED)
def test_no_fixed_value_is_copied_from_the_truth(campaign: str) -> None:
    spec = yaml.safe_load((ROOT / "specs" / f"{campaign}.yaml").read_text())
    truth = list(numbers(yaml.safe_load((ROOT / "examples" / campaign / "truth.yaml")
                                        .read_text())))
    assert copied(spec, truth) == []
    for fid, fit in (spec.get("fits") or {}).items():
        for k, v in (fit.get("fixed") or {}).items():
            assert v == 0 or (isinstance(v, str) and v.split(".", 1)[0] in ("phugoid", "fits")), (
                f"{campaign}: fits.{fid}.fixed.{k} = {v!r} is neither a reference nor a "
                "structural zero")


def test_the_check_finds_a_copied_value() -> None:
    """The check can fail: the former 717 cruise fit fixed 1/T_theta2 at 0.7092 (truth
    0.7092) and omega_ph at 0.055 (truth 0.0548)."""
    spec = {"fits": {"q": {"fixed": {"inv_T_theta2": 0.7092, "omega_ph": 0.055, "tau": 0.0,
                                     "zeta_ph": "phugoid.p.zeta"}}}}
    assert copied(spec, [0.7092, 0.0548054, 0.0]) == [
        "fits.q.fixed.inv_T_theta2 = 0.7092 (truth 0.7092)",
        "fits.q.fixed.omega_ph = 0.055 (truth 0.0548054)"]

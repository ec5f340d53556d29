"""Registry: the criterion ids are part of the spec contract."""

from __future__ import annotations

import pytest

from fqcheck.criteria import CriterionInputs, evaluate, list_criteria
from fqcheck.errors import SpecError

IDS = ["cap", "zeta_sp", "omega_sp", "omega_sp_T_theta2", "equivalent_time_delay", "muad",
       "bandwidth", "phase_rate", "dropback", "neal_smith", "dutch_roll", "roll_mode", "spiral"]


def test_ids_and_listing() -> None:
    items = list_criteria()
    assert [i.id for i in items] == IDS
    assert all(i.title and i.references for i in items)


@pytest.mark.parametrize("cid", IDS)
def test_empty_inputs_give_a_reason_not_an_exception(cid: str) -> None:
    v = evaluate(cid, CriterionInputs(subject="fit1"), id="check-7")
    assert (v.evaluated, v.passed, v.id, v.subject) == (False, False, "check-7", "fit1")
    assert v.reason.endswith(".")


def test_unknown_criterion() -> None:
    with pytest.raises(SpecError) as exc:
        evaluate("cap2", CriterionInputs())
    assert exc.value.key == "criterion"

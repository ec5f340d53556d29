"""Boundary data: validation, provenance, overrides, and the reference's tags kept exactly."""

from __future__ import annotations

import pytest

from fqcheck.criteria import Options, available_sets, default_boundaries, load_boundaries
from fqcheck.criteria.boundaries import CONFIDENCE_TAGS, BoundarySet
from fqcheck.errors import SpecError


def test_every_shipped_number_has_source_and_tag() -> None:
    for name in available_sets():
        bset = load_boundaries(name)
        for ref in bset.entries.values():
            assert ref.set == name
            assert ref.source.strip()
            assert ref.confidence in CONFIDENCE_TAGS and ref.confidence != "spec"


def test_reference_tags_kept() -> None:
    b = default_boundaries()
    # [unverified] in criteria.md -> shipped flagged
    for key in ("omega_sp.C.III.level_1.omega_sp", "muad.upper_phase.exponent_s",
                "muad.lower_phase.exponent_s", "bandwidth.A.level_1.region",
                "neal_smith.A.omega_bw", "cap.B.level_3.zeta_sp"):
        assert b.entries[key].confidence == "unverified", key
    assert b.entries["equivalent_time_delay.level_1.tau"].confidence == "1src"
    assert b.entries["equivalent_time_delay.level_1.tau"].value == (None, 0.10)
    assert b.entries["cap.C.level_2.cap"].value == (0.05, 10.0)
    assert b.entries["cap.C.level_2.cap"].confidence == "2src"
    alt = load_boundaries(["mil-std-1797a", "mil-std-1797a-alternative"])
    assert alt.entries["cap.C.level_2.cap"].value == (0.096, 10.0)
    assert alt.entries["cap.C.level_2.cap"].confidence == "unverified"
    assert b.entries["dropback.satisfactory.region"].value == (
        (0.0, 1.0), (0.0, 3.0), (0.06, 3.0), (0.3, 1.0))


@pytest.mark.parametrize(("entry", "key"), [
    ({"value": 1.0, "confidence": "2src"}, "x.level_1.q.source"),
    ({"value": 1.0, "source": "s", "confidence": "maybe"}, "x.level_1.q.confidence"),
    ({"value": [3.0, 1.0], "source": "s", "confidence": "2src"}, "x.level_1.q.value"),
    ({"value": "abc", "source": "s", "confidence": "2src"}, "x.level_1.q.value"),
    ({"value": [[0, 1], [2]], "source": "s", "confidence": "2src"}, "x.level_1.q.value"),
    ({"source": "s", "confidence": "2src"}, "x.level_1.q"),
    ({"value": 1.0, "source": "s", "confidence": "2src", "colour": 1}, "x.level_1.q"),
])
def test_malformed_data_names_the_key(entry: dict, key: str) -> None:
    with pytest.raises(SpecError) as exc:
        BoundarySet.from_mapping({"set": "mine", "boundaries": {"x.level_1.q": entry}})
    assert exc.value.key == key


def test_unknown_set_and_missing_fields() -> None:
    with pytest.raises(SpecError, match="no shipped boundary set"):
        load_boundaries("mil-std-9999")
    with pytest.raises(SpecError) as exc:
        BoundarySet.from_mapping({"boundaries": {}})
    assert exc.value.key == "set"


def test_overrides_are_marked_spec() -> None:
    b = default_boundaries().with_overrides({
        "equivalent_time_delay.level_1.tau": [None, 0.12],
        "equivalent_time_delay.level_2.tau": {"value": [None, 0.18], "source": "Company FQ-7"},
    })
    r1, r2 = (b.entries[f"equivalent_time_delay.level_{n}.tau"] for n in (1, 2))
    assert (r1.set, r1.confidence, r1.units, r1.value) == ("spec", "spec", "s", (None, 0.12))
    assert r2.source == "Company FQ-7"
    with pytest.raises(SpecError) as exc:
        default_boundaries().with_overrides({"cap.A.level_1.cap": [4.0, 1.0]})
    assert exc.value.key == "cap.A.level_1.cap.value"


def test_options_validation_names_the_key() -> None:
    for kw, key in ((dict(category="D"), "category"), (dict(aircraft_class="V"), "aircraft_class"),
                    (dict(required_level=4), "required_level"),
                    (dict(coherence_threshold=1.5), "coherence_threshold")):
        with pytest.raises(SpecError) as exc:
            Options(**kw)
        assert exc.value.key == key
    with pytest.raises(SpecError) as exc:
        Options.from_mapping({"catgory": "A"})
    assert exc.value.key == "catgory"

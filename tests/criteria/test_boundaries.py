"""Boundary data: provenance of every shipped number, editions, alternatives, overrides."""

from __future__ import annotations

import re
from importlib import resources

import pytest

from fqcheck.criteria import Options, available_sets, default_boundaries, load_boundaries
from fqcheck.criteria.boundaries import (
    CONFIDENCE_TAGS,
    DEFAULT_SETS,
    STANDARDS,
    BoundarySet,
    edition_sets,
    secondary_sources,
)
from fqcheck.criteria.inputs import FLIGHT_PHASES
from fqcheck.criteria.verdict import BoundaryRef
from fqcheck.errors import SpecError

DOCUMENTS = {"MIL-F-8785C": "5 November 1980", "MIL-STD-1797A": "30 Jan 1990 with Notice 3, 2004"}


def _all_refs() -> list[BoundaryRef]:
    out = []
    for name in available_sets():
        for ref in load_boundaries(name).entries.values():
            out += [ref, *ref.alternatives]
    return out


def test_every_shipped_number_names_its_document_and_confirming_sources() -> None:
    known = secondary_sources()
    for ref in _all_refs():
        where = f"{ref.name} {ref.variant}"
        assert ref.document and ref.edition and ref.ref, where
        assert ref.confidence in CONFIDENCE_TAGS and ref.confidence != "spec", where
        assert ref.confirmed_by and set(ref.confirmed_by) <= set(known), where
        if ref.confidence == "2src":
            assert len(ref.confirmed_by) >= 2, where
        # the citation says the document, edition and paragraph/table/figure
        assert ref.source.startswith(f"{ref.document} ({ref.edition}) {ref.ref}"), where
        if ref.document in DOCUMENTS:
            assert ref.edition == DOCUMENTS[ref.document], where


def test_no_citation_points_outside_the_package() -> None:
    folder = resources.files("fqcheck.criteria").joinpath("boundaries")
    for p in folder.iterdir():
        text = p.read_text(encoding="utf-8")
        assert "criteria.md" not in text and "criteria-audit" not in text, p.name
        assert not re.search(r"\brecollect", text, re.IGNORECASE), p.name
    for ref in _all_refs():
        assert "criteria.md" not in ref.source and "criteria.md" not in ref.note


def test_every_source_id_is_used_and_described() -> None:
    refs = _all_refs()
    used = {s for ref in refs for s in ref.confirmed_by}
    notes = " ".join(ref.note for ref in refs)
    for sid, info in secondary_sources().items():
        assert info["what"] and info["where"], sid
        assert sid in used or sid in notes, f"source {sid} confirms nothing"


def test_editions() -> None:
    assert set(STANDARDS) == {"MIL-STD-1797A", "MIL-F-8785C"}
    assert edition_sets("MIL-STD-1797A") == DEFAULT_SETS
    for std, sets in STANDARDS.items():
        b = default_boundaries(std)
        # the selected document's numbers win where both give one
        doc = "mil-std-1797a" if std == "MIL-STD-1797A" else "mil-f-8785c"
        assert sets[-1] == doc
        assert b.entries["dutch_roll.B.level_1.zeta_d"].set == doc
    a, c = default_boundaries("MIL-STD-1797A"), default_boundaries("MIL-F-8785C")
    assert a.entries["cap.B.level_3.zeta_sp"].value == (0.10, None)
    assert c.entries["cap.B.level_3.zeta_sp"].value == (0.15, None)
    assert a.entries["cap.C.level_2.cap"].value == (0.05, 10.0)
    assert c.entries["cap.C.level_2.cap"].value == (0.036, 10.0)
    # numbers only MIL-F-8785C gives stay in force under MIL-STD-1797A, citing 8785C
    floor = a.entries["omega_sp.C.IV.level_2.omega_sp"]
    assert floor.set == "mil-f-8785c" and floor.ref.startswith("3.2.2.1.1, Figure 3")
    with pytest.raises(SpecError, match="unknown standard"):
        edition_sets("MIL-F-8785B")


def test_disputed_values_are_named_alternatives_each_way() -> None:
    a, c = default_boundaries("MIL-STD-1797A"), default_boundaries("MIL-F-8785C")
    for key in ("cap.B.level_3.zeta_sp", "cap.C.level_2.cap", "omega_sp.A.level_3.omega_sp"):
        (alt_a,), (alt_c,) = a.entries[key].alternatives, c.entries[key].alternatives
        assert alt_a.value == c.entries[key].value and alt_a.document == "MIL-F-8785C"
        assert alt_c.value == a.entries[key].value and alt_c.document == "MIL-STD-1797A"


def test_corrected_numbers() -> None:
    b = default_boundaries()
    assert b.entries["omega_sp_T_theta2.C.level_1.omega_sp_T_theta2"].value == (1.25, None)
    assert b.entries["omega_sp_T_theta2.C.level_2.region"].value[2:4] == ((0.4, 0.7),
                                                                          (0.25, 1.1))
    assert b.entries["dropback.satisfactory.region"].value == (
        (0.0, 1.0), (0.0, 3.0), (0.055, 3.0), (0.3, 1.0))
    assert b.entries["neal_smith.A.omega_bw"].value == 3.0
    assert b.entries["neal_smith.level_2.region"].value[:2] == ((-30.0, 12.1875),
                                                              (90.0, 5.4375))
    assert b.entries["bandwidth.A.level_1.region"].value[1:3] == ((11.2, 0.0), (8.8, 0.06))
    for gone in ("muad.upper_phase.exponent_s", "muad.lower_phase.exponent_s",
                 "omega_sp.C.III.level_1.omega_sp", "bandwidth.C.level_1.region"):
        assert gone not in b, gone
    assert "roll_mode.level_2.T_R" not in b  # Level 2 roll mode per row of Table VII now
    assert b.entries["roll_mode.C.II-C.level_2.T_R"].value == (None, 1.4)
    assert b.entries["roll_mode.C.II-L.level_2.T_R"].value == (None, 3.0)
    assert b.entries["dutch_roll.CO.IV.level_1.zeta_d"].value == (0.4, None)


def test_unverified_only_where_no_source_confirms_the_document_value() -> None:
    b = default_boundaries()
    unverified = sorted(k for k, r in b.entries.items() if r.unverified)
    assert unverified == ["bandwidth.A.level_1.region", "bandwidth.A.level_2.region",
                          "neal_smith.level_1.region", "neal_smith.level_2.region",
                          "phase_rate.pio.phase_rate"]


@pytest.mark.parametrize(("entry", "key"), [
    ({"value": 1.0, "confidence": "2src"}, "x.level_1.q.source"),
    ({"value": 1.0, "source": "s", "confidence": "maybe"}, "x.level_1.q.confidence"),
    ({"value": [3.0, 1.0], "source": "s", "confidence": "2src"}, "x.level_1.q.value"),
    ({"value": "abc", "source": "s", "confidence": "2src"}, "x.level_1.q.value"),
    ({"value": [[0, 1], [2]], "source": "s", "confidence": "2src"}, "x.level_1.q.value"),
    ({"source": "s", "confidence": "2src"}, "x.level_1.q"),
    ({"value": 1.0, "source": "s", "confidence": "2src", "colour": 1}, "x.level_1.q"),
    ({"value": 1.0, "document": "D", "ref": "1", "confirmed_by": ["Nobody"],
      "confidence": "2src"}, "x.level_1.q.confirmed_by"),
    ({"value": 1.0, "source": "s", "confidence": "2src", "alternatives": [{"value": 2.0}]},
     "x.level_1.q.alternatives[0]"),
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
    assert "_sources" not in available_sets()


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
                    (dict(coherence_threshold=1.5), "coherence_threshold"),
                    (dict(flight_phase="XX"), "flight_phase"),
                    (dict(category="A", flight_phase="PA"), "flight_phase"),
                    (dict(standard="MIL-F-8785B"), "standard"),
                    (dict(enforce_unverified="yes"), "enforce_unverified")):
        with pytest.raises(SpecError) as exc:
            Options(**kw)
        assert exc.value.key == key
    with pytest.raises(SpecError) as exc:
        Options.from_mapping({"catgory": "A"})
    assert exc.value.key == "catgory"
    assert Options(category="c", aircraft_class="ii-c", flight_phase="pa").aircraft_class == "II-C"
    assert {FLIGHT_PHASES[p] for p in ("CO", "GA", "TF")} == {"A"}

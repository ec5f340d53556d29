"""The first page: why the claim is or is not shown, what in the data bears on it, what to
re-fly, what is left open.

``claim_items``: every required check or comparison that did not pass, one or two sentences
why and what would resolve it. ``quality_warnings``: the data-quality warnings on the data
behind those items, near-identical ones merged (the numbers that differ become ranges).
``refly``: per test point (dataset), the re-fly a resolve sentence or a finding asks for,
with the sweep time it implies. ``open_items``: what the verdict does not cover
(checks not evaluated, advisory checks, alternatives that would change a Level, the
unvalidated use of the MUAD envelopes for A-vs-B).
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from typing import Any

from fqcheck.report.results import Results
from fqcheck.report.summary import STATUS_MARK, status_of
from fqcheck.report.words import brief, mend, record_factor, sentence

#: Finding codes that ask for a re-fly, and the words for it.
REFLY_CODES = {
    "clipping": "smaller inputs (a channel clipped)",
    "record_length": "a longer record",
    "coherence": "more input where the coherence is low",
    "input_content": "more input where the input is weak",
    "trim_drift": "a re-trim before each sweep (the aircraft drifted off trim)",
}


def _category(text: str) -> str:
    m = re.search(r"Category ([A-C])\b", text)
    return m.group(1) if m else ""


def _subjects(results: Results, ref: str) -> tuple[set[str], set[str]]:
    """(responses, datasets) behind a fit or response id."""
    fit = results.fits.get(ref)
    rids = set(fit.responses) if fit is not None else {ref}
    datasets = {results.response_datasets.get(r, "") for r in rids} - {""}
    if fit is not None and ref in results.fit_datasets:
        datasets.add(results.fit_datasets[ref])
    return rids, datasets


def claim_items(results: Results) -> list[dict[str, Any]]:
    """The claim's items that did not pass, each: id, status, why, resolve (brief), and the
    responses and datasets behind it."""
    out: list[dict[str, Any]] = []
    for v in results.checks:
        status = status_of(v)
        if not v.in_claim or status == "PASS":
            continue
        why = v.outcome_reason or v.reason
        if not v.evaluated:
            why = v.reason or why
        cat = _category(why) or str(v.details.get("category", ""))
        why = sentence(brief(why, cat))
        if v.level is not None and v.required_level:
            why += f"; Level {v.required_level} required"
        resolve = v.resolve if v.evaluated else ""
        rids, datasets = _subjects(results, v.subject)
        out.append({"id": v.id, "anchor": "", "status": status,
                    "css": status.lower().replace(" ", "-"), "mark": STATUS_MARK[status],
                    "what": f"{v.criterion.replace('_', ' ')} on {v.subject}",
                    "why": why, "resolve": sentence(brief(resolve, cat)) if resolve else "",
                    "factor": record_factor(v.resolve), "responses": rids,
                    "datasets": datasets, "data_bound": v.evaluated})
    for c in results.comparisons:
        if not c.required or c.verdict == "pass":
            continue
        parts = [p for p in c.components if p.decides and p.outcome == c.verdict]
        why = "; ".join(
            [f"{p.name}: {_lower_first(brief(p.summary or p.sentence)).rstrip('.')}"
             for p in parts[:1]]
            + [f"{p.name}: {p.outcome} (Section 5)" for p in parts[1:]]) or (
            c.reasons[0] if c.reasons else "")
        rids, datasets = set(), set()
        for side in (c.baseline, c.candidate):
            r, d = _subjects(results, side)
            rids |= r
            datasets |= d
        out.append({"id": c.id, "anchor": "", "status": c.verdict.upper(), "css": c.verdict,
                    "mark": STATUS_MARK[c.verdict.upper()],
                    "what": f"{c.kind.replace('_', ' ')}: {c.candidate} against {c.baseline}",
                    "why": sentence(mend(why)),
                    "resolve": sentence(brief(c.resolve)) if c.resolve else "",
                    "factor": record_factor(c.resolve), "responses": rids,
                    "datasets": datasets, "data_bound": True})
    return out


def merged_rows(items: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """The items for the first page's table: those with the same verdict, reason and
    resolve (say four checks on missing boundaries) in one row naming them all."""
    rows: dict[tuple[str, str, str], dict[str, Any]] = {}
    for it in items:
        key = (it["status"], it["why"], it["resolve"])
        if key in rows:
            rows[key]["ids"].append((it["id"], it["anchor"]))
        else:
            rows[key] = {**it, "ids": [(it["id"], it["anchor"])]}
    return list(rows.values())


def _lower_first(text: str) -> str:
    """A sentence continued after a colon: its first word in lower case unless a name."""
    word = text.split(" ", 1)[0]
    return text[:1].lower() + text[1:] if word.isalpha() and word[1:].islower() else text


_NUMBER = re.compile(r"[-+]?\d+(?:\.\d+)?")


def merge_findings(findings: Iterable[tuple[str, str, str, str]]) -> list[dict[str, str]]:
    """(severity, code, subject, message) rows with the same wording apart from their
    numbers merged into one: subjects listed, each differing number as its range."""
    groups: dict[tuple[str, str, str], list[tuple[str, str]]] = {}
    for severity, code, subject, message in findings:
        template = _NUMBER.sub("#", message)
        groups.setdefault((severity, code, template), []).append((subject, message))
    out = []
    for (severity, code, template), rows in groups.items():
        numbers = [[float(x) for x in _NUMBER.findall(m)] for _, m in rows]
        texts = [_NUMBER.findall(m) for _, m in rows]
        pieces = template.split("#")
        msg = pieces[0]
        for k, piece in enumerate(pieces[1:]):
            col = [n[k] for n in numbers]
            lo, hi = min(col), max(col)
            if lo == hi:
                msg += texts[0][k]
            else:
                a = next(t[k] for t, n in zip(texts, numbers, strict=True) if n[k] == lo)
                b = next(t[k] for t, n in zip(texts, numbers, strict=True) if n[k] == hi)
                msg += f"{a} to {b}"
            msg += piece
        subjects = list(dict.fromkeys(s for s, _ in rows))
        out.append({"severity": severity, "code": code, "subjects": ", ".join(subjects),
                    "n": str(len(subjects)), "message": mend(msg).strip().rstrip(".")})
    return out


def _finding_dataset(results: Results, subject: str) -> str:
    for t in results.timing:
        if t.id == subject:
            return t.dataset
    if subject in results.response_datasets:
        return results.response_datasets[subject]
    return results.fit_datasets.get(subject, subject if subject in results.datasets else "")


def quality_warnings(results: Results, items: list[dict[str, Any]]) -> list[dict[str, str]]:
    """The warnings on the responses and datasets behind the items that did not pass."""
    rids = set().union(*(it["responses"] for it in items)) if items else set()
    datasets = set().union(*(it["datasets"] for it in items)) if items else set()
    rows = []
    for f in results.findings:
        if f.severity != "warning":
            continue
        if f.subject in rids or _finding_dataset(results, f.subject) in datasets:
            rows.append((f.severity, f.code, f.subject, f.message))
    return merge_findings(rows)


def _condition(results: Results, ds: str) -> str:
    d = results.datasets.get(ds)
    if d is None:
        return ""
    cond = d.condition
    for key in ("config", "configuration", "test_point", "test_card"):
        if key in cond:
            return str(cond[key])
    return ""


def refly(results: Results, items: list[dict[str, Any]]) -> list[dict[str, str]]:
    """Per dataset behind a failed or inconclusive item: what to fly again and why."""
    asks: dict[str, list[str]] = {}
    resolves: dict[str, list[str]] = {}
    longer: dict[str, list[tuple[float, int, str]]] = {}
    flown = {k for k, d in results.datasets.items() if d.kind == "measured"}  # not models
    for it in items:
        if it["factor"] is not None:
            for ds in sorted(it["datasets"] & flown):
                longer.setdefault(ds, []).append((*it["factor"], it["id"]))
    for ds, needs in longer.items():
        factor, sweeps, _ = max(needs)
        d = results.datasets.get(ds)
        minutes = ""
        if d is not None and d.duration_s:
            minutes = f", ≈ {factor * d.duration_s / 60.0:.0f} min"
        asks[ds] = [f"≤ {factor:.1f}× the record length ({sweeps}× the sweeps{minutes})"]
        resolves[ds] = [i for *_, i in sorted(needs, reverse=True)]
    seen: set[tuple[str, str]] = set()
    bound = [it for it in items if it["data_bound"]]  # a missing boundary is no re-fly
    rids = set().union(*(it["responses"] for it in bound)) if bound else set()
    for f in results.findings:
        if f.severity != "warning" or f.code not in REFLY_CODES or f.subject not in rids:
            continue
        ds = _finding_dataset(results, f.subject)
        if ds in flown and (ds, f.code) not in seen:
            seen.add((ds, f.code))
            asks.setdefault(ds, []).append(REFLY_CODES[f.code])
            resolves.setdefault(ds, []).append(f.subject)
    out = []
    for ds, what in asks.items():
        cond = _condition(results, ds)
        label = f"{ds} ({cond})" if cond and cond != ds else ds
        out.append({"dataset": label, "what": "; ".join(dict.fromkeys(what)),
                    "resolves": ", ".join(dict.fromkeys(resolves.get(ds, [])))})
    return out


def open_items(results: Results) -> list[str]:
    """What the verdict does not cover, one sentence each."""
    out: list[str] = []
    ne = [v for v in results.checks if not v.evaluated]
    if ne:
        out.append(f"{len(ne)} check{'s' if len(ne) > 1 else ''} could not be evaluated "
                   f"({', '.join(v.id for v in ne)}): " + brief(ne[0].reason, _category(
                       ne[0].reason)).rstrip("."))
    adv = [v for v in results.checks if v.advisory]
    if adv:
        out.append(f"{len(adv)} advisory check{'s' if len(adv) > 1 else ''} "
                   f"({', '.join(v.id for v in adv)}) rest on boundaries no public source "
                   "confirms: shown, never part of the claim")
    alt = [v for v in results.checks if v.alternatives]
    if alt:
        out.append("a disputed boundary reading would change the outcome of "
                   + ", ".join(v.id for v in alt) + " (the check's text names it)")
    informational = [v.id for v in results.checks if not v.required] + [
        c.id for c in results.comparisons if not c.required]
    if informational:
        out.append(f"{len(informational)} item{'s are' if len(informational) > 1 else ' is'} "
                   "informational (required: false in the spec)")
    if results.comparisons:
        out.append("the MUAD envelopes were defined for LOES mismatch; their use for "
                   "differences between data sets is not validated (seed)")
    late = [t for t in results.timing if t.exceeds]
    if late:
        out.append("channel timing beyond tolerance in " + ", ".join(
            sorted({t.dataset for t in late})) + ": declare the delay the data-quality "
            "section gives and run again (no re-fly needed)")
    return [sentence(s) for s in out]

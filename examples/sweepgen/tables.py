"""README building blocks: column units and meanings, Markdown tables, piloted-record tables."""

from __future__ import annotations

from collections.abc import Sequence

from .records import Built, PilotedRecord

UNITS = {"time": "s", "col_force": "lb", "col_pos": "in", "q": "deg/s", "theta": "deg",
         "nz": "g", "alpha": "deg", "V_tas": "m/s", "elevator": "deg",
         "q_model": "deg/s", "q_tifs": "deg/s", "q_command": "deg/s", "q_platform": "deg/s"}


COLUMN_DOC = {
    "time": "time from the start of the record",
    "col_force": "control column force, pull positive (the pilot's input)",
    "col_pos": "control column position, aft positive, absolute (trim offset included)",
    "q": "pitch rate, nose up positive",
    "theta": "pitch attitude, absolute (trim attitude included)",
    "nz": "normal load factor at the c.g., total (1 g in trimmed flight)",
    "alpha": "angle-of-attack vane (body alpha plus the gust angle), absolute",
    "V_tas": "true airspeed, absolute",
    "elevator": "elevator position, trailing edge up positive (a pull is positive)",
    "q_model": "pitch rate computed by the model computer",
    "q_tifs": "pitch rate of the in-flight simulator",
    "q_command": "pitch rate command to the motion platform",
    "q_platform": "pitch rate of the motion platform",
}


def fmt(v: object, digits: int = 4) -> str:
    if isinstance(v, float):
        return f"{v:.{digits}g}"
    return str(v)


def md_table(header: Sequence[str], rows: Sequence[Sequence[object]]) -> str:
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(fmt(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


def columns_table(built: Built) -> str:
    rows = [(f"`{n}`", UNITS[n], COLUMN_DOC[n]) for n in built.columns]
    return md_table(("column", "units", "meaning"), rows)


def segments_rows(name: str, b: Built) -> list[list[object]]:
    rows = []
    for e in b.events:
        if e["event"] == "trim":
            continue
        extra = ""
        if "omega_min" in e:
            extra = f"{fmt(e['omega_min'], 3)} to {fmt(e['omega_max'], 3)} rad/s nominal"
        if "release_s" in e:
            extra = f"release at {e['release_s']} s, {e['force_lb']} lb pull"
        rows.append([f"`{name}.csv`", e["event"], f"{e['start_s']:.2f}", f"{e['end_s']:.2f}",
                     extra])
    return rows


def piloted_tables(recs: list[object], built: list[Built]) -> str:
    """The truth of piloted records as Markdown tables."""
    R = [r for r in recs if isinstance(r, PilotedRecord)]
    parts = ["## Columns\n", columns_table(built[0]), ""]
    parts += ["## Records and flight conditions\n", md_table(
        ("file", "condition", "configuration", "altitude ft", "V_tas m/s", "weight lb",
         "c.g. %MAC", "sample Hz", "length s", "seed"),
        [[f"`{r.name}.csv`", r.condition["config"], r.condition.get("configuration", ""),
          r.condition["altitude_ft"], r.condition["V_tas_mps"], r.condition.get("weight_lb", ""),
          r.condition.get("cg_percent_mac", ""), r.sample_hz,
          f"{b.columns['time'][-1]:.2f}", r.seed] for r, b in zip(R, built, strict=True)]), ""]
    parts += ["## Segments (seconds from the start of the file)\n",
              "Input active from start to end; the pilot is at trim between the events. "
              "A sweep segment for analysis may extend 2-5 s either side into trim.\n",
              md_table(("file", "event", "start s", "end s", "content"),
                       [row for r, b in zip(R, built, strict=True)
                        for row in segments_rows(r.name, b)]), ""]
    parts += ["## Feel system truth: col_pos/col_force\n",
              "delta/F = K_s w^2 e^(-T s) / (s^2 + 2 zeta w s + w^2); seed Eq. 6's K = K_s w^2.\n",
              md_table(("file", "K_s in/lb", "Eq. 6 K", "omega rad/s", "zeta", "T s"),
                       [[f"`{r.name}.csv`", r.feel.static_gain_in_per_lb, r.feel.eq6_K,
                         r.feel.omega, r.feel.zeta, r.feel.delay_s] for r in R]), ""]
    inp = "col_pos" if R[0].control is None else "elevator"
    unit = "in" if inp == "col_pos" else "deg"
    a_rows = []
    for r, b in zip(R, built, strict=True):
        a = b.truth["airframe"]
        assert isinstance(a, dict)
        a_rows.append([f"`{r.name}.csv`", a["K_q"], a["omega_ph"], a["zeta_ph"], a["inv_T_theta1"],
                       a["inv_T_theta2"], a["omega_sp"], a["zeta_sp"], a["tau_s"],
                       a["n_alpha_g_per_rad"], a["CAP"], a["omega_sp_T_theta2"]])
    parts += [f"## Aircraft truth: q/{inp} (seed Eq. 4, exact)\n",
              f"q/{inp} = K_q s (s + 1/T_theta1)(s + 1/T_theta2) e^(-tau s) / "
              "([s^2 + 2 zeta_ph w_ph s + w_ph^2][s^2 + 2 zeta_sp w_sp s + w_sp^2]); "
              f"K_q in (deg/s)/{unit}. The equivalent delay is tau (pure delay, the rational part "
              "is exactly fourth order). n/alpha = (V/g)(1/T_theta2) in g/rad, "
              "CAP = w_sp^2/(n/alpha) in 1/s^2.\n",
              md_table(("file", "K_q", "w_ph", "zeta_ph", "1/T_th1", "1/T_th2", "w_sp", "zeta_sp",
                        "tau s", "n/alpha", "CAP", "w_sp T_th2"), a_rows), ""]
    n_rows = []
    for r, b in zip(R, built, strict=True):
        a = b.truth["airframe"]
        assert isinstance(a, dict)
        z = ", ".join(f"{v:.4g}" for v in a["inv_T_nz"])
        n_rows.append([f"`{r.name}.csv`", a["K_nz"], z])
    parts += [f"## Aircraft truth: nz/{inp} (seed Eq. 5, exact)\n",
              f"nz/{inp} = K_nz prod(s + 1/T_nz,i) e^(-tau s) / (same denominator), nz at the c.g. "
              "(tail lift gives the direct term and a right-half-plane zero, 1/T_nz < 0; "
              "a zero at s = 0 because a held input leaves 1 g flight after the phugoid).\n",
              md_table(("file", f"K_nz g/{unit}", "1/T_nz,i (rad/s)"), n_rows), ""]
    e_rows = []
    for r, b in zip(R, built, strict=True):
        e = b.truth["end_to_end_q_col_force_equivalent"]
        bw = b.truth["bandwidth_theta_col_force"]
        assert isinstance(e, dict) and isinstance(bw, dict)
        e_rows.append([f"`{r.name}.csv`", e["K_q"], e["omega_sp"], e["zeta_sp"], e["tau_s"],
                       e["cost"], bw["omega_BW_phase"], bw["omega_BW_gain"], bw["omega_180"],
                       bw["tau_p_s"]])
    parts += ["## End-to-end truth: q/col_force and theta/col_force\n",
              "q/col_force = (q/" + inp + ")(" + inp + "/col_force), exact in `truth.yaml`. "
              "Equivalent Eq. 4 parameters: best fit of the exact response, seed Eq. 3 cost "
              "(K = 0.02, 20 log-spaced points, 0.1-10 rad/s), phugoid and 1/T_theta1,2 fixed "
              "at the airframe values. Bandwidth from the exact theta/col_force (phase -135 deg; "
              "gain 6 dB above the gain at -180 deg; tau_p from the phase at 2 w_180).\n",
              md_table(("file", "K (deg/s)/lb", "w_sp", "zeta_sp", "tau s", "cost",
                        "w_BW,phase", "w_BW,gain", "w_180", "tau_p s"), e_rows), ""]
    s_rows = []
    for r in R:
        s = r.sensors
        s_rows.append([f"`{r.name}.csv`", r.turbulence.sigma_w_mps, r.turbulence.L_w_m,
                       r.remnant_lb]
                      + [f"{s[c].noise_sd:g} / {s[c].lsb:g} / {s[c].delay_s:g}" if c in s else "-"
                         for c in ("col_force", "col_pos", "elevator", "q", "theta", "nz",
                                   "alpha")])
    parts += ["## Noise, turbulence and sensor delays\n",
              "Dryden vertical gust (sigma_w, L_w) entering as alpha_g = w_g/V; pilot remnant: "
              "first-order low-pass noise on the true force (part of the input, it is measured). "
              "Sensor cells: noise sd / quantisation step / delay s. A sensor delay is a known "
              "synchronisation offset: correct it (e.g. the spec's channel `delay`) before "
              "fitting equivalent delays.\n",
              md_table(("file", "sigma_w m/s", "L_w m", "remnant lb", "col_force lb", "col_pos in",
                        "elevator deg", "q deg/s", "theta deg", "nz g", "alpha deg"), s_rows), ""]
    o_rows = [[f"`{r.name}.csv`"] + [fmt(r.sensors[c].offset) if c in r.sensors else "-"
                                     for c in ("col_pos", "theta", "nz", "alpha", "V_tas")]
              for r in R]
    parts += ["## Trim offsets in the recorded columns\n",
              "The simulation is incremental about trim; these constants are added to the "
              "measured columns.\n",
              md_table(("file", "col_pos in", "theta deg", "nz g", "alpha deg", "V_tas m/s"),
                       o_rows), ""]
    d_rows = []
    for r, b in zip(R, built, strict=True):
        d = b.truth["derivatives"]
        assert isinstance(d, dict)
        d_rows.append([f"`{r.name}.csv`"] + [d[k] for k in ("X_u", "X_alpha", "Z_u", "Z_alpha",
                                                             "M_alpha", "M_q", "M_delta",
                                                             "Z_delta")])
    parts += ["## Dimensional derivatives of the simulated airframe\n",
              "State space in stability axes (u m/s, alpha rad, q rad/s, theta rad), level "
              f"flight; input {inp} ({unit}) delayed by tau; see `Airframe` in "
              "`examples/sweepgen/models.py`.\n",
              md_table(("file", "X_u 1/s", "X_alpha m/s^2", "Z_u 1/s", "Z_alpha m/s^2",
                        "M_alpha 1/s^2", "M_q 1/s", f"M_delta 1/(s^2 {unit})",
                        f"Z_delta m/(s^2 {unit})"), d_rows), ""]
    return "\n".join(parts)

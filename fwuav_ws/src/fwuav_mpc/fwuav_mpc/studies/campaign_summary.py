"""A campaign's summary (summary.json) from its table alone: outcome fractions per scale, the error
band per boundary, the ultimate bound and the decay rate (docs/model.md §8.1). Read by the campaign
and by its figures; imports neither."""
from __future__ import annotations

import json
import math

import numpy as np

from fwuav_sim.outputs import finite

#: A run's outcome, the ``outcome`` column of runs.parquet.
OUTCOMES = ("stabilised", "not_stabilised", "left_envelope", "controller_error")


def summarize(table, bound_from: int = 10) -> dict:
    """summary.json (docs/campaigns.md): per scale the outcome fractions and the error per
    boundary (median, 10 % and 90 % quantiles over the runs still inside the envelope there), and
    the ultimate bound and decay rate:

    ultimate bound b = max of e_k over k >= bound_from, over the runs with e_0 < 1 that stayed in the
    envelope (those that left are counted apart). Decay rate lambda = min over the runs with
    e_0 > b that stayed in the envelope, and over their boundaries k >= 1 up to and including the
    first with e_k <= b, of (ln e_0 - ln e_k) / k: every such run satisfies e_k <= e_0 exp(-lambda k)
    until it reaches the bound.
    """
    cols = table.to_pydict()
    n = table.num_rows
    E = np.array(cols["error"], dtype=float).reshape(n, -1) if n else np.zeros((0, 1))
    periods = E.shape[1] - 1
    scales = np.array(cols["scale"], dtype=float)
    outcome = np.array(cols["outcome"], dtype=object)
    per_scale = []
    for s in sorted(set(scales.tolist())):
        m = scales == s
        Es = E[m]
        band = []
        for k in range(periods + 1):
            v = Es[:, k][np.isfinite(Es[:, k])]
            band.append({"period": k, "runs": int(v.size),
                         "median": finite(np.median(v)) if v.size else None,
                         "p10": finite(np.quantile(v, 0.1)) if v.size else None,
                         "p90": finite(np.quantile(v, 0.9)) if v.size else None})
        per_scale.append({"scale": float(s), "runs": int(m.sum()),
                          **{f"fraction_{o}": float(np.mean(outcome[m] == o)) for o in OUTCOMES},
                          "error_by_period": band})
    left = outcome == "left_envelope"
    lost = left | (outcome == "controller_error")  # no errors after the run stopped
    bound = {"from_period": bound_from, "value": None, "runs": 0, "left_envelope_excluded": 0,
             "controller_error_excluded": 0, "note": None}
    decay = {"value": None, "runs": 0, "note": None}
    if periods < bound_from:
        bound["note"] = f"needs at least {bound_from} periods; the table has {periods}"
        decay["note"] = "needs the ultimate bound"
    else:
        start_low = E[:, 0] < 1.0
        ok = start_low & ~lost
        bound.update(runs=int(ok.sum()), left_envelope_excluded=int((start_low & left).sum()),
                     controller_error_excluded=int((start_low & lost & ~left).sum()))
        if ok.any():
            b = float(np.max(E[ok, bound_from:]))
            bound["value"] = b
            rates = []
            for e in E[(E[:, 0] > b) & ~lost]:
                for k in range(1, periods + 1):
                    rates.append((math.log(e[0]) - math.log(e[k])) / k)
                    if e[k] <= b:
                        break
            decay["runs"] = int(((E[:, 0] > b) & ~lost).sum())
            if rates:
                decay["value"] = float(min(rates))
            else:
                decay["note"] = "no run inside the envelope started above the bound"
        else:
            bound["note"] = "no run started below 1 and stayed in the envelope"
            decay["note"] = "needs the ultimate bound"
    meta = (table.schema.metadata or {}).get(b"fwuav.campaign")
    extra = {}
    if "wind" in cols:  # the wind axis (docs/wind.md): the outcome fractions per wind, and per wind and scale
        winds = np.array(cols["wind"], dtype=object)
        extra["per_wind"] = [
            {"wind": w, "runs": int((winds == w).sum()),
             **{f"fraction_{o}": float(np.mean(outcome[winds == w] == o)) for o in OUTCOMES},
             "per_scale": [{"scale": float(s), "runs": int(((winds == w) & (scales == s)).sum()),
                            **{f"fraction_{o}": float(np.mean(outcome[(winds == w) & (scales == s)] == o))
                               for o in OUTCOMES}}
                           for s in sorted(set(scales[winds == w].tolist()))]}
            for w in dict.fromkeys(cols["wind"])]
    if "estimate_rms_x_m" in cols:  # on estimated state (docs/sensing.md): the estimate's RMS errors, median over runs
        extra["estimate_rms_median"] = {c: finite(np.nanmedian(np.array(cols[c], dtype=float))) if n else None
                                        for c in cols if c.startswith("estimate_rms_")}
    return {"runs": n, "periods": periods, "campaign": json.loads(meta) if meta else None,
            "fraction": {o: float(np.mean(outcome == o)) if n else None for o in OUTCOMES},
            "controller_errors": int(np.sum(outcome == "controller_error")),
            "per_scale": per_scale, "ultimate_bound": bound, "decay_rate_per_period": decay, **extra}


def strict_json(obj) -> str:
    """JSON with NaN/inf as null; refuses anything else non-standard."""
    def clean(o):
        if isinstance(o, float):
            return finite(o)
        if isinstance(o, dict):
            return {k: clean(v) for k, v in o.items()}
        if isinstance(o, (list, tuple)):
            return [clean(v) for v in o]
        return o
    return json.dumps(clean(obj), indent=2, allow_nan=False) + "\n"

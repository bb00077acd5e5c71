"""Calibration of the force-drop rule (panto_mj.discover.rupture.drops) on the shipped concealed recordings.

    python benchmarks/rupture_drops.py

For every recording of data/concealed/: σ_R (given, else estimated from the
data), the number of drops found, and the most negative loading-pair
statistic s·ΔR/(√2 σ_R) (a drop needs < −K_DROP).  Rows are split by the
answer key into recordings without rupture (must show no drop: the
false-drop count and its exact upper 95 % binomial bound) and with rupture
(the drops found).
"""
from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from panto_mj.discover.rupture.drops import K_DROP, detect_drops, drop_statistics  # noqa: E402
from panto_mj.discover.locate import estimate_sigma  # noqa: E402
from panto_mj.io.recording import read_recording  # noqa: E402


def main():
    from scipy.stats import beta
    key = json.loads((ROOT / "tests" / "concealed_key.json").read_text())
    rows = {"no rupture": [], "rupture": []}
    print(f"{'recording':>10} {'truth':>34} {'σ_R (N)':>9} {'given':>5} {'min z':>8} {'drops':>5}")
    for p in sorted((ROOT / "data" / "concealed").glob("rec_*.csv")):
        rec = read_recording(p.with_suffix(""))
        sig = estimate_sigma(rec)["R_N"]
        z = drop_statistics(rec, sig)
        d = detect_drops(rec, sig)
        k = key.get(p.stem, {})
        eff = k.get("effects", [k.get("verdict", "?")])
        rup = any("rupture" in e for e in eff)
        rows["rupture" if rup else "no rupture"].append(len(d))
        print(f"{p.stem:>10} {'+'.join(eff) or 'none':>34} {sig:9.4g} {'R_N' in rec.sigma!s:>5} "
              f"{z.min():8.2f} {len(d):5d}")
    n = len(rows["no rupture"])
    false = sum(1 for c in rows["no rupture"] if c)
    up = float(beta.ppf(0.95, false + 1, n - false)) if false < n else 1.0
    print(f"\nK_DROP = {K_DROP:g}: recordings without rupture with a drop: {false}/{n} "
          f"(upper 95 % bound {up:.0%}); rupture recordings with ≥ 1 drop: "
          f"{sum(1 for c in rows['rupture'] if c)}/{len(rows['rupture'])}")


if __name__ == "__main__":
    main()

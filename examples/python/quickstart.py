"""Quick start: the seed pair healthy and with a 35 % cracked pinion tooth, DTE of both.

    pip install ./crates/geardyn-py matplotlib
    python examples/python/quickstart.py          # writes out/python/quickstart-dte.png

Run from the repository root (or anywhere: the case path is taken relative to this file).
"""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # write a file; no window needed
import matplotlib.pyplot as plt  # noqa: E402

import geardyn as gd  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
OUT = ROOT / "out" / "python"

healthy = gd.Case.from_file(ROOT / "examples" / "paper.toml")
# The same pair with a root crack of 35 % severity on one pinion tooth (one [[fault]] more):
cracked = gd.Case.from_file(ROOT / "examples" / "paper-crack-35.toml")

runs = {"healthy": gd.simulate(healthy), "cracked 35 %": gd.simulate(cracked)}

fig, ax = plt.subplots(figsize=(9, 4))
for label, run in runs.items():
    s = run.summary
    print(f"{label:>13}: DTE peak-to-peak {s['dte_m']['peak_to_peak'] * 1e6:.3f} µm, "
          f"dynamic factor {s['dynamic_factor']:.4f}, FM4 {s['indicators']['fm4']}")
    ax.plot(run["t_s"], run["dte_m"] * 1e6, label=label, linewidth=0.8)
ax.set_xlabel("time t (s)")
ax.set_ylabel("dynamic transmission error δ (µm)")
ax.set_title("Seed pair (z = 19/34) at its Table 1 operating point")
ax.legend()
fig.tight_layout()
OUT.mkdir(parents=True, exist_ok=True)
fig.savefig(OUT / "quickstart-dte.png", dpi=120)
print(f"wrote {OUT / 'quickstart-dte.png'}")

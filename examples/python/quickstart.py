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

fig, axes = plt.subplots(2, 1, figsize=(9, 5.5), sharex=True, sharey=True)
for ax, (label, run) in zip(axes, runs.items()):
    s = run.summary
    fm4 = s["indicators"]["fm4"]
    print(f"{label:>13}: DTE peak-to-peak {s['dte_m']['peak_to_peak'] * 1e6:.3f} µm, "
          f"dynamic factor {s['dynamic_factor']:.4f}, "
          f"FM4 {'n/a (at the numerical floor)' if fm4 is None else f'{fm4:.2f}'}")
    ax.plot(run["t_s"], run["dte_m"] * 1e6, linewidth=0.6)
    ax.set_title(label, loc="left", fontsize=10)
    ax.set_ylabel("DTE δ (µm)")
axes[-1].set_xlabel("time t (s)")
fig.suptitle("Seed pair (z = 19/34) at its Table 1 operating point: dynamic transmission error")
fig.tight_layout()
OUT.mkdir(parents=True, exist_ok=True)
fig.savefig(OUT / "quickstart-dte.png", dpi=120)
print(f"wrote {OUT / 'quickstart-dte.png'}")

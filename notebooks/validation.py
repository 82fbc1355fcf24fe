# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     name: python3
#     display_name: Python 3
# ---

# %% [markdown]
# # Validation: a real record replayed, references without measurements, a report
#
# `vehdyn validate` runs the cases of `validation/`: every case names its simulation, its data
# and how the data's columns map to model channels (unit, sign, offset), the windows to compare
# and the criteria. This notebook runs them, prints the metric table, writes the HTML report
# and shows one overlay.

# %%
# %matplotlib inline
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from vehdyn.validation.case import load_case, shipped_cases
from vehdyn.validation.quantities import Context
from vehdyn.validation.report import reference_label, table_lines, write_html
from vehdyn.validation.runner import run_case

# %% [markdown]
# ## All shipped cases
# The real passenger-car record is looked for next to its case, in `$VEHDYN_VALIDATION_DATA`
# and in `shared/validation-data` beside the checkout (validation/README.md); where it is
# absent the case is skipped with a message naming the places searched.

# %%
context = Context()
results = [run_case(c, context=context) for c in shipped_cases()]
print("\n".join(table_lines(results)))
print("report:", write_html(results, Path("validation_report")))

# %% [markdown]
# ## The replayed record: measured against simulated
# The sedan is driven by the record's steering-wheel angle and speed. The shaded bands are the
# ISO/TS 18571 inner (5 %) and outer (50 %) corridors around the measurement.

# %%
replay = next(r for r in results if r.name == "revsted_replay")
if replay.comparisons:
    fig, ax = plt.subplots(len(replay.comparisons), 1, figsize=(9, 8), sharex=True)
    for a, c in zip(ax, replay.comparisons, strict=True):
        amp = np.max(np.abs(c.measured))
        a.fill_between(c.time, c.measured - 0.5 * amp, c.measured + 0.5 * amp, alpha=0.1)
        a.plot(c.time, c.measured, label=reference_label(replay))
        a.plot(c.time, c.simulated, label="simulated")
        a.set_ylabel(f"{c.channel} [{replay.result[c.channel].attrs['units']}]")
        a.set_title(f"ISO/TS 18571 rating {c.metrics['iso_overall']:.2f}")
        a.legend(fontsize=8)
    ax[-1].set_xlabel("time [s]")
else:
    print(replay.status, replay.message)

# %% [markdown]
# ## A reference without measurement: the tank's ride frequencies
# Eigenvalues of the linearised multibody PT-91 against the hand calculation from the
# torsion-bar stiffness and the arm geometry.

# %%
tank = next(r for r in results if r.name == "pt91_references")
for c in tank.checks:
    print(f"{c.quantity:40s} {c.value:10.4g}  expected {c.expected:10.4g} +- {c.tolerance:.2g}"
          f"  {'pass' if c.passed else 'FAIL'}")
print(load_case("pt91_references").spec.description)

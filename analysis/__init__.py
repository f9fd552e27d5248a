"""The analysis: peaks, statistics, claims and figures, from the sessions' logs and tables."""

from sims.numerics import pin

pin()  # before anything loads NumPy, as sims does (sims.numerics)

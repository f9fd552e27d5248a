"""The panel's analysis: the claims' verdicts over the members (:mod:`.verdicts`), the power of
its paired test (:mod:`.power`), PD against the field's compensators over the members
(:mod:`.baselines`), which drawn unknowns decide a claim (:mod:`.dependence`) and
that method's validation (:mod:`.dependence_validation`)."""

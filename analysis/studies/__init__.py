"""The studies' analysis, one folder or module per study: the panel's verdicts, power and
dependence (:mod:`analysis.studies.panel`), the guidelines' sweeps
(:mod:`analysis.studies.guidelines`), the realism variants and the engines. No rule of a
configuration's own run reads them, so editing them reruns no session and no configuration's claims
(workflow/rules/common.smk)."""
